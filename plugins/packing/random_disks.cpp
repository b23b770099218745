#include <algorithm>
#include <cmath>

#include "gouge/error.hpp"
#include "gouge/random.hpp"
#include "gouge/units.hpp"
#include "packing.hpp"

namespace gouge::packing {

const ParamList& RandomDisks::params() {
  static const ParamList p = [] {
    ParamList l = {
        Param::string("group", "group of the disks").def("gouge"),
        Param::integer("count", "number of disks").at_least(1),
        Param::vec2("x_range", "m", "x extent of the box; absent: [0, period_x]").opt(),
        Param::vec2("y_range", "m", "y extent of the box (disks lie fully inside)"),
        Param::enumeration("distribution", {"uniform", "power_law"},
                           "radii uniform in [r_min, r_max], or power law N(>r) ∝ r^-exponent")
            .def("uniform"),
        Param::real("r_min", "m", "smallest radius").above(0),
        Param::real("r_max", "m", "largest radius").above(0),
        Param::real("exponent", "", "power-law exponent D of N(>r) ∝ r^-D (2D fractal dimension)").def("1.6").above(0),
        Param::integer("seed", "random seed: the same seed gives the same packing everywhere").def("1"),
        Param::integer("max_attempts", "placement attempts per disk before giving up").def("100000").at_least(1),
    };
    for (auto& d : Material::params()) l.push_back(d);
    return l;
  }();
  return p;
}

RandomDisks::RandomDisks(const Params& p, Scene& s) : p_(p), mat_(p) {
  if (p.real("r_min") > p.real("r_max")) throw p.error("r_min", "r_min must not exceed r_max");
  if (!p.has("x_range") && !s.cell.periodic(0))
    throw p.error("x_range", "give x_range, or make the domain periodic along x (domain.period_x)");
  auto yr = p.vec2("y_range");
  if (yr[1] - yr[0] < 2 * p.real("r_max")) throw p.error("y_range", "the box is thinner than the largest disk");
}

void RandomDisks::generate(Scene& s) {
  Random rng(static_cast<std::uint64_t>(p_.integer("seed")));
  const std::size_t n = static_cast<std::size_t>(p_.integer("count"));
  const double r0 = p_.real("r_min"), r1 = p_.real("r_max"), D = p_.real("exponent");
  const bool power = p_.str("distribution") == "power_law";
  std::vector<double> radii(n);
  for (auto& r : radii) {
    const double u = rng.uniform();
    if (power && r1 > r0) {
      // Inverse of F(r) = (r0^-D - r^-D)/(r0^-D - r1^-D).
      const double a = std::pow(r0, -D), b = std::pow(r1, -D);
      r = std::pow(a - u * (a - b), -1.0 / D);
    } else {
      r = r0 + u * (r1 - r0);
    }
  }
  std::sort(radii.begin(), radii.end(), std::greater<>());

  const auto xr = p_.has("x_range") ? p_.vec2("x_range") : std::array<double, 2>{0.0, s.cell.period[0]};
  const auto yr = p_.vec2("y_range");
  const bool px = s.cell.periodic(0) && std::fabs((xr[1] - xr[0]) - s.cell.period[0]) < 1e-12 * s.cell.period[0];
  const double Lx = s.cell.period[0];
  // Overlap checks through a grid of cells of size 2 r_max.
  const double h = 2.0 * radii.front();
  const int nx = std::max(1, static_cast<int>((xr[1] - xr[0]) / h)), ny = std::max(1, static_cast<int>((yr[1] - yr[0]) / h));
  const double cw = (xr[1] - xr[0]) / nx, ch = (yr[1] - yr[0]) / ny;
  std::vector<std::vector<std::array<double, 3>>> grid(static_cast<std::size_t>(nx) * ny);
  auto cell_of = [&](double x, double y) {
    int cx = std::clamp(static_cast<int>((x - xr[0]) / cw), 0, nx - 1);
    int cy = std::clamp(static_cast<int>((y - yr[0]) / ch), 0, ny - 1);
    return std::pair<int, int>{cx, cy};
  };
  const std::int32_t g = s.add_group(p_.str("group"));
  const std::int64_t max_attempts = p_.integer("max_attempts");
  double placed_area = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double r = radii[k];
    bool ok = false;
    double x = 0, y = 0;
    for (std::int64_t a = 0; a < max_attempts && !ok; ++a) {
      x = px ? rng.uniform(xr[0], xr[1]) : rng.uniform(xr[0] + r, xr[1] - r);
      y = rng.uniform(yr[0] + r, yr[1] - r);
      auto [cx, cy] = cell_of(x, y);
      ok = true;
      for (int dy = -1; dy <= 1 && ok; ++dy) {
        const int yy = cy + dy;
        if (yy < 0 || yy >= ny) continue;
        for (int dx = -1; dx <= 1 && ok; ++dx) {
          int xx = cx + dx;
          double shift = 0;
          if (px) {
            if (xx < 0) {
              xx += nx;
              shift = -Lx;
            } else if (xx >= nx) {
              xx -= nx;
              shift = Lx;
            }
          } else if (xx < 0 || xx >= nx) {
            continue;
          }
          for (const auto& o : grid[static_cast<std::size_t>(yy) * nx + xx]) {
            const double ddx = o[0] + shift - x, ddy = o[1] - y, rr = o[2] + r;
            if (ddx * ddx + ddy * ddy < rr * rr) {
              ok = false;
              break;
            }
          }
        }
      }
    }
    if (!ok) {
      const double box = (xr[1] - xr[0]) * (yr[1] - yr[0]);
      throw Error("random_disks: could not place disk " + std::to_string(k + 1) + " of " + std::to_string(n) +
                  " after " + std::to_string(max_attempts) + " attempts (area fraction so far " +
                  std::to_string(placed_area / box) +
                  "); random placement jams near 0.55: enlarge y_range or lower count, then compact the packing with a "
                  "wall controller");
    }
    auto [cx, cy] = cell_of(x, y);
    grid[static_cast<std::size_t>(cy) * nx + cx].push_back({x, y, r});
    mat_.add(s, g, x, y, r);
    placed_area += M_PI * r * r;
  }
}

}  // namespace gouge::packing
