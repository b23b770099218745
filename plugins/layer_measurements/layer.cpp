// Helpers shared by the layer measurements: groups, the wall/base pair.
#include "gouge/error.hpp"
#include "layer_measurements.hpp"

namespace gouge::layer {

std::int32_t resolve_group(const Params& p, const Scene& s, const std::string& key, bool allow_empty) {
  const std::string& g = p.str(key);
  if (g.empty()) {
    if (allow_empty) return -1;
    throw p.error(key, "give the group of the " + key + " disks");
  }
  std::int32_t id = s.group_id(g);
  if (id < 0) {
    std::string groups;
    for (const auto& n : s.group_names) groups += " " + n;
    throw p.error(key, "no particle group '" + g + "' in this scene (groups:" + (groups.empty() ? " none" : groups) +
                           "); the walls plugin's wall_row generator makes wall groups" +
                           (allow_empty ? "; give " + key + ": \"\" if the scene has none" : std::string()));
  }
  const auto& grp = s.particles.col(s.p.group);
  bool any = false;
  for (std::int32_t gi : grp) any = any || gi == id;
  if (!any) throw p.error(key, "particle group '" + g + "' has no particles");
  return id;
}

ParamList Walls::params() {
  return {
      Param::string("wall", "group of the moving wall's disks").def("top_wall"),
      Param::string("base", "group of the fixed base wall's disks").def("bottom_wall"),
  };
}

Walls::Walls(const Params& p, const Scene& s)
    : wall_(resolve_group(p, s, "wall", false)), base_(resolve_group(p, s, "base", false)) {
  if (wall_ == base_) throw p.error("base", "the wall and the base must be different groups");
}

void Walls::setup(const Scene& s) {
  const WallState w = state(s);
  dir_ = w.y_wall > w.y_base ? 1.0 : -1.0;
  h0_ = thickness(w);
  x0_ = w.x_wall;
  if (!(h0_ > 0))
    throw Error("the initial layer thickness between the wall surfaces is " + std::to_string(h0_) +
                " m; the wall and base rows overlap");
}

WallState Walls::state(const Scene& s) const {
  const auto& P = s.particles;
  const double* x = P.col(s.p.x).data();
  const double* y = P.col(s.p.y).data();
  const double* vx = P.col(s.p.vx).data();
  const double* r = P.col(s.p.radius).data();
  const double* fx = P.col(s.p.fx).data();
  const double* fy = P.col(s.p.fy).data();
  const std::int32_t* g = P.col(s.p.group).data();
  WallState w;
  std::size_t nw = 0, nb = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (g[i] == wall_) {
      ++nw;
      w.x_wall += x[i];
      w.y_wall += y[i];
      w.vx_wall += vx[i];
      w.r_wall += r[i];
      w.fx_wall += fx[i];
      w.fy_wall += fy[i];
    } else if (g[i] == base_) {
      ++nb;
      w.x_base += x[i];
      w.y_base += y[i];
      w.vx_base += vx[i];
      w.r_base += r[i];
      w.fx_base += fx[i];
      w.fy_base += fy[i];
    }
  }
  if (nw > 0) {
    const double inv = 1.0 / static_cast<double>(nw);
    w.x_wall *= inv;
    w.y_wall *= inv;
    w.vx_wall *= inv;
    w.r_wall *= inv;
  }
  if (nb > 0) {
    const double inv = 1.0 / static_cast<double>(nb);
    w.x_base *= inv;
    w.y_base *= inv;
    w.vx_base *= inv;
    w.r_base *= inv;
  }
  return w;
}

double require_period_x(const Params& p, const Scene& s, const std::string& key) {
  if (!s.cell.periodic(0))
    throw p.error(key, "a sheared layer needs a periodic domain along x (domain.period_x): stresses are forces over period_x · t");
  return s.cell.period[0];
}

}  // namespace gouge::layer
