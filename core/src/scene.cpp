#include "gouge/scene.hpp"

#include <utility>

#include "gouge/error.hpp"
#include "gouge/reduce.hpp"
#include "gouge/thread_team.hpp"

namespace gouge {

namespace dof {
std::int32_t parse(const std::string& letters) {
  std::int32_t m = 0;
  for (char ch : letters) {
    switch (ch) {
      case 'x': m |= x; break;
      case 'y': m |= y; break;
      case 'z': m |= z; break;
      case 'X': m |= rx; break;
      case 'Y': m |= ry; break;
      case 'Z': m |= rz; break;
      default:
        throw Error(std::string("bad blocked-DOF letter '") + ch + "' (use x y z for translations, X Y Z for rotations)");
    }
  }
  return m;
}
std::string format(std::int32_t m) {
  std::string s;
  if (m & x) s += 'x';
  if (m & y) s += 'y';
  if (m & z) s += 'z';
  if (m & rx) s += 'X';
  if (m & ry) s += 'Y';
  if (m & rz) s += 'Z';
  return s;
}
}  // namespace dof

Scene::Scene() {
  auto real = [&](const char* n, const char* unit, const char* doc, bool ckpt = true) {
    return particles.add<double>(ColumnSpec{n, ColumnType::Real, unit, doc, ckpt});
  };
  p.x = real("x", "m", "position x (never wrapped into the periodic cell)");
  p.y = real("y", "m", "position y");
  p.vx = real("vx", "m/s", "velocity x (leapfrog: at the half step before `time`)");
  p.vy = real("vy", "m/s", "velocity y");
  p.omega = real("omega", "rad/s", "angular velocity about z");
  p.theta = real("theta", "rad", "rotation angle about z");
  // Forces are recomputed every step, but checkpointed all the same: a run
  // resumed or branched from the state then samples the wall stresses of
  // that state (they read these) instead of zeros.
  p.fx = real("fx", "N", "force x accumulated this step");
  p.fy = real("fy", "N", "force y accumulated this step");
  p.torque = real("torque", "N m", "torque about z accumulated this step");
  p.radius = real("radius", "m", "radius");
  p.mass = real("mass", "kg", "mass (after any density scaling)");
  p.inertia = real("inertia", "kg m^2", "moment of inertia about z");
  p.group = particles.add<std::int32_t>(ColumnSpec{"group", ColumnType::Int32, "", "group index (see /groups)", true});
  p.dofs = particles.add<std::int32_t>(
      ColumnSpec{"blocked_dofs", ColumnType::Int32, "", "blocked DOFs, YADE bits x=1 y=2 z=4 X=8 Y=16 Z=32", true});
  p.uid = particles.add<std::int32_t>(ColumnSpec{
      "uid", ColumnType::Int32, "", "identity: the particle's row when the scene was built (rows are re-sorted in space)",
      true});

  auto i32 = [&](const char* n, const char* doc) {
    return contacts.add<std::int32_t>(ColumnSpec{n, ColumnType::Int32, "", doc, true});
  };
  c.id1 = i32("id1", "first particle (row; in outputs: its uid)");
  c.id2 = i32("id2", "second particle (row; in outputs: its uid), uid1 < uid2; -(w + 1) for flat wall w");
  c.shift_x = i32("shift_x", "periodic image of particle 2 along x, in periods");
  c.shift_y = i32("shift_y", "periodic image of particle 2 along y, in periods");
}

// In parallel from worth_threads_light's size on (8192 particles by
// default), split as the force reduction and the integrator split the
// particles (static, by row), so that each thread zeroes the rows it then
// sums into and integrates. Serial in a two-thread run, the fills pulled
// the other core's lines across: at 1e4 disks 29 µs a step against 6 µs in
// a one-thread run; in parallel 9 µs, the step 0.959x (interleaved A/B, 11
// rounds, same bits). At 2e3 disks in parallel they were no faster.
void Scene::zero_forces() {
  double* fx = particles.col(p.fx).data();
  double* fy = particles.col(p.fy).data();
  double* tq = particles.col(p.torque).data();
  const std::size_t n = particles.size();
  parallel_ranges(n, worth_threads_light(n), [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      fx[i] = 0.0;
      fy[i] = 0.0;
      tq[i] = 0.0;
    }
  });
  force_reset_pending = false;
}

void Scene::permute_particles(const std::vector<std::int32_t>& order) {
  const std::size_t n = particles.size();
  particles.permute(order);
  std::vector<std::int32_t> new_row(n);
  for (std::size_t i = 0; i < n; ++i) new_row[static_cast<std::size_t>(order[i])] = static_cast<std::int32_t>(i);
  for (auto id : {c.id1, c.id2})
    for (std::int32_t& v : contacts.col(id))
      if (v >= 0) v = new_row[static_cast<std::size_t>(v)];
  ++particles_generation;
  ++contacts_generation;
}

std::vector<std::int32_t> Scene::rows_by_uid() const {
  const auto& u = particles.col(p.uid);
  bool identity = true;
  for (std::size_t i = 0; i < u.size() && identity; ++i) identity = u[i] == static_cast<std::int32_t>(i);
  if (identity) return {};
  std::vector<std::int32_t> rows(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) rows[static_cast<std::size_t>(u[i])] = static_cast<std::int32_t>(i);
  return rows;
}

void Scene::assign_uids() {
  auto& u = particles.col(p.uid);
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = static_cast<std::int32_t>(i);
}

std::int32_t Scene::group_id(const std::string& name) const {
  for (std::size_t i = 0; i < group_names.size(); ++i)
    if (group_names[i] == name) return static_cast<std::int32_t>(i);
  return -1;
}
std::int32_t Scene::add_group(const std::string& name) {
  if (std::int32_t g = group_id(name); g >= 0) return g;
  // Group names are single tokens: packing files write them as the fourth
  // column and HDF5 stores them as strings, so an empty name or one with a
  // space would not read back as the same group.
  if (name.empty()) throw Error("a group name must not be empty");
  for (unsigned char ch : name)
    if (ch <= ' ' || ch == 0x7f)
      throw Error("group name '" + name + "' contains a space or a control character; use one word, e.g. 'gouge'");
  group_names.push_back(name);
  return static_cast<std::int32_t>(group_names.size() - 1);
}

std::size_t Scene::publish(const std::string& name, const std::string& unit, const std::string& doc,
                           const std::string& owner) {
  if (std::size_t i = find_quantity(name); i != npos) {
    throw Error("quantity '" + name + "' is published by both '" + quantities[i].owner + "' and '" + owner + "'");
  }
  quantities.push_back(PublishedQuantity{name, unit, doc, owner, 0.0, {}});
  return quantities.size() - 1;
}
std::size_t Scene::publish_computed(const std::string& name, const std::string& unit, const std::string& doc,
                                    const std::string& owner, std::function<double(const Scene&)> compute) {
  const std::size_t i = publish(name, unit, doc, owner);
  quantities[i].compute = std::move(compute);
  return i;
}
std::size_t Scene::find_quantity(const std::string& name) const {
  for (std::size_t i = 0; i < quantities.size(); ++i)
    if (quantities[i].name == name) return i;
  return npos;
}

}  // namespace gouge
