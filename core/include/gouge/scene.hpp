// The scene: everything a simulation state is. Particle and contact tables
// (contiguous columns), groups, the periodic cell, time, and published
// scalar quantities. Engines change it; measurements only read it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gouge/balance.hpp"
#include "gouge/table.hpp"
#include "gouge/workspace.hpp"

namespace gouge {

// Blocked degrees of freedom, with YADE's bit values and "xyzXYZ" letters
// (lowercase: translations, uppercase: rotations). A blocked DOF keeps the
// velocity it was given; that is how velocity-driven walls work.
namespace dof {
inline constexpr std::int32_t x = 1, y = 2, z = 4, rx = 8, ry = 16, rz = 32;
inline constexpr std::int32_t all2d = x | y | rz;
std::int32_t parse(const std::string& letters);  // throws Error on a bad letter
// True unless both translations are blocked (a driven or fixed particle).
inline bool translation_free(std::int32_t mask) { return (mask & (x | y)) != (x | y); }
std::string format(std::int32_t mask);
}  // namespace dof

// Periodic cell, periodic per axis. A period of 0 means "not periodic".
// Positions are never wrapped (as in YADE): a contact stores the integer image
// shift of its second particle.
struct Cell {
  double period[2] = {0.0, 0.0};
  bool periodic(int axis) const { return period[axis] > 0.0; }
};

// A smooth straight wall: the line through `point` with unit `normal`
// pointing into the domain. Contacts with it go through the same contact law
// as disk-disk contacts; in the contact table its id2 is -(index + 1).
struct FlatWall {
  std::string name;
  double point[2] = {0.0, 0.0};
  double normal[2] = {0.0, 1.0};
  double velocity[2] = {0.0, 0.0};  // imposed; the wall moves rigidly
  double force[2] = {0.0, 0.0};     // force the particles exert on it this step
};

class Scene;

// A named scalar that an engine publishes each step (e.g. a wall's force)
// for measurements to sample. Looked up by name once, read by index, with
// Scene::quantity_value. A computed quantity (compute set) is evaluated from
// the state when read, e.g. a contact law's elastic energy, which only the
// law knows how to compute and which is needed only when sampled; it is not
// checkpointed (the state determines it).
struct PublishedQuantity {
  std::string name, unit, doc, owner;
  double value = 0.0;
  std::function<double(const Scene&)> compute;
};

class Scene {
 public:
  Scene();

  Table particles{"particles"};
  Table contacts{"contacts"};

  // Core particle columns, always present.
  struct ParticleColumns {
    ColumnId<double> x, y, vx, vy, omega, theta, fx, fy, torque, radius, mass, inertia;
    ColumnId<std::int32_t> group, dofs, uid;
  } p;
  // Core contact columns, always present: the pair and the periodic image of
  // particle 2 (x2 + shift·period).
  struct ContactColumns {
    ColumnId<std::int32_t> id1, id2, shift_x, shift_y;
  } c;

  Cell cell;
  std::vector<FlatWall> flat_walls;
  // Incremented whenever the contact list is rebuilt (rows added, removed or
  // reordered), so engines that index contacts can refresh their indices.
  std::uint64_t contacts_generation = 0;
  // Incremented whenever particle rows are reordered (the collider sorts
  // them in space), so engines that keep particle rows can refresh them.
  // A particle's identity is its `uid`; outputs are written in uid order.
  std::uint64_t particles_generation = 0;
  // Set by a contact law whose contacts all have the same tangent
  // stiffnesses (cundall_strack with a constant kn: ks = ratio kn) instead
  // of storing them in contact columns kn and ks (16 B per pair);
  // contact::StiffnessView reads whichever the law provides.
  struct UniformStiffness {
    bool set = false;
    double kn = 0.0, ks = 0.0;  // N/m
  } uniform_stiffness;
  // Working memory for whoever is running (workspace.hpp); mutable because
  // it is not the scene's state: const readers between steps (the critical
  // timestep) use it too.
  mutable Workspace workspace;
  // The threads' ranges of the particles' blocks of kParticleBlock
  // (balance.hpp), one partition for the loops over particles (the force
  // reduction, the integrator): a particle's rows then stay in the cache of
  // the core that wrote them, where two partitions learned apart put their
  // edges at different particles. Not the scene's state (mutable): which
  // thread runs a block changes no bits.
  mutable BalancedSplit particle_split;
  // A force reset (force_resetter) not yet carried out: the particles'
  // forces and torques are to be read as zero. The first engine after it
  // that touches them either starts their sums itself, assigning where it
  // would add (Engine::starts_force_sums: cundall_strack's force
  // reduction), or finds them zeroed by the core just before its step
  // (settle_force_reset, engine.hpp); the core also zeroes them at the end
  // of a step that left the reset pending. At 1e6 disks the reset's own pass
  // over the forces was 2 % of a step. Never set between steps.
  bool force_reset_pending = false;
  void zero_forces();  // fx, fy and torque to 0, and force_reset_pending cleared
  // Set by an engine to end the run after this step (e.g. the end of a wall
  // velocity program); the reason is printed and stored.
  std::string stop_request;

  double time = 0.0;   // s
  double dt = 0.0;     // s
  std::int64_t step = 0;
  int threads = 1;

  // Groups ("gouge", "bottom_wall", ...) by index in particles' `group` column.
  std::vector<std::string> group_names;
  std::int32_t group_id(const std::string& name) const;  // -1 if unknown
  std::int32_t add_group(const std::string& name);      // returns existing or new id

  // Published quantities.
  std::size_t publish(const std::string& name, const std::string& unit, const std::string& doc,
                      const std::string& owner);
  std::size_t publish_computed(const std::string& name, const std::string& unit, const std::string& doc,
                               const std::string& owner, std::function<double(const Scene&)> compute);
  std::size_t find_quantity(const std::string& name) const;  // npos if absent
  // The value of quantity i: computed now for a computed one, else stored.
  double quantity_value(std::size_t i) const {
    const PublishedQuantity& q = quantities[i];
    return q.compute ? q.compute(*this) : q.value;
  }
  std::vector<PublishedQuantity> quantities;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  std::size_t size() const { return particles.size(); }

  // Reorders the particles (new row i is old row order[i]) and renames the
  // contacts' particles to match; bumps both generations.
  void permute_particles(const std::vector<std::int32_t>& order);
  // Rows in uid order: rows_by_uid()[u] is the row of the particle with uid u.
  // Empty when the rows are in uid order already (nothing was sorted).
  std::vector<std::int32_t> rows_by_uid() const;
  // Gives every particle its row as uid (after generation).
  void assign_uids();
};

}  // namespace gouge
