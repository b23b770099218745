#include "gouge/error.hpp"
#include "gouge/h5.hpp"
#include "packing.hpp"

namespace gouge::packing {

const ParamList& Hdf5Snapshot::params() {
  static const ParamList p = {
      Param::path("file", "a gouge output file (relative to the scene file)"),
      Param::integer("snapshot", "snapshot index; -1: the last one").def("-1").at_least(-1),
      Param::boolean("zero_velocities", "start at rest instead of with the snapshot's velocities").def("false"),
      Param::real("density_scale", "", "extra mass scaling applied to the snapshot's masses").def("1").above(0),
  };
  return p;
}

Hdf5Snapshot::Hdf5Snapshot(const Params& p, Scene&) : p_(p) {}

void Hdf5Snapshot::generate(Scene& s) {
  const std::string& path = p_.str("file");
  h5::quiet();
  try {
    h5::Id f = h5::open_file(path, false);
    h5::Id snaps = h5::open_group(f, "snapshots");
    std::vector<std::string> names = h5::list(snaps);
    std::int64_t count = static_cast<std::int64_t>(names.size());
    if (count == 0) throw Error("it has no snapshots");
    std::int64_t k = p_.integer("snapshot") < 0 ? count - 1 : p_.integer("snapshot");
    if (k >= count) throw Error("it has " + std::to_string(count) + " snapshots, not " + std::to_string(k + 1));
    std::vector<std::string> groups = h5::read_strings(f, "groups");
    h5::Id g = h5::open_group(snaps, std::to_string(k) + "/particles");
    auto real = [&](const char* n) { return h5::read_array<double>(g, n); };
    auto x = real("x"), y = real("y"), vx = real("vx"), vy = real("vy"), w = real("omega"), th = real("theta"),
         r = real("radius"), m = real("mass"), I = real("inertia");
    auto grp = h5::read_array<std::int32_t>(g, "group");
    auto dofs = h5::read_array<std::int32_t>(g, "blocked_dofs");
    const std::size_t n = x.size();
    for (const auto* v : {&y, &vx, &vy, &w, &th, &r, &m, &I})
      if (v->size() != n) throw Error("snapshot " + std::to_string(k) + " has columns of different lengths");
    if (grp.size() != n || dofs.size() != n) throw Error("snapshot " + std::to_string(k) + " has columns of different lengths");
    const bool zero = p_.boolean("zero_velocities");
    const double scale = p_.real("density_scale");
    auto& P = s.particles;
    const std::size_t first = P.append_rows(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (grp[i] < 0 || static_cast<std::size_t>(grp[i]) >= groups.size())
        throw Error("particle " + std::to_string(i) + " has group index " + std::to_string(grp[i]) + " outside /groups");
      const std::size_t j = first + i;
      P.col(s.p.x)[j] = x[i];
      P.col(s.p.y)[j] = y[i];
      P.col(s.p.vx)[j] = zero ? 0.0 : vx[i];
      P.col(s.p.vy)[j] = zero ? 0.0 : vy[i];
      P.col(s.p.omega)[j] = zero ? 0.0 : w[i];
      P.col(s.p.theta)[j] = th[i];
      P.col(s.p.radius)[j] = r[i];
      P.col(s.p.mass)[j] = m[i] * scale;
      P.col(s.p.inertia)[j] = I[i] * scale;
      P.col(s.p.group)[j] = s.add_group(groups[static_cast<std::size_t>(grp[i])]);
      P.col(s.p.dofs)[j] = dofs[i];
    }
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw p_.error("file", "cannot take particles from '" + path + "': " + e.what());
  }
}

}  // namespace gouge::packing
