// The scene: everything a simulation state is. Particle and contact tables
// (contiguous columns), groups, the periodic cell, time, and published
// scalar quantities. Engines change it; measurements only read it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gouge/table.hpp"

namespace gouge {

// Blocked degrees of freedom, with YADE's bit values and "xyzXYZ" letters
// (lowercase: translations, uppercase: rotations). A blocked DOF keeps the
// velocity it was given; that is how velocity-driven walls work.
namespace dof {
inline constexpr std::int32_t x = 1, y = 2, z = 4, rx = 8, ry = 16, rz = 32;
inline constexpr std::int32_t all2d = x | y | rz;
std::int32_t parse(const std::string& letters);  // throws Error on a bad letter
std::string format(std::int32_t mask);
}  // namespace dof

// Periodic cell, periodic per axis. A period of 0 means "not periodic".
// Positions are never wrapped (as in YADE): a contact stores the integer image
// shift of its second particle.
struct Cell {
  double period[2] = {0.0, 0.0};
  bool periodic(int axis) const { return period[axis] > 0.0; }
};

// A named scalar that an engine publishes each step (e.g. a wall's force)
// for measurements to sample. Looked up by name once, read by index.
struct PublishedQuantity {
  std::string name, unit, doc, owner;
  double value = 0.0;
};

class Scene {
 public:
  Scene();

  Table particles{"particles"};
  Table contacts{"contacts"};

  // Core particle columns, always present.
  struct ParticleColumns {
    ColumnId<double> x, y, vx, vy, omega, theta, fx, fy, torque, radius, mass, inertia;
    ColumnId<std::int32_t> group, dofs;
  } p;
  // Core contact columns, always present: the pair and the periodic image of
  // particle 2 (x2 + shift·period).
  struct ContactColumns {
    ColumnId<std::int32_t> id1, id2, shift_x, shift_y;
  } c;

  Cell cell;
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
  std::size_t find_quantity(const std::string& name) const;  // npos if absent
  std::vector<PublishedQuantity> quantities;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  std::size_t size() const { return particles.size(); }
};

}  // namespace gouge
