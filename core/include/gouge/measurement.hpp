// Measurements sample scalar series (µf, volume strain, kinetic energy, ...)
// every `output.every` steps. They see the scene as const: asking for output
// can never change a trajectory.
#pragma once

#include <string>
#include <vector>

#include "gouge/component.hpp"
#include "gouge/scene.hpp"

namespace gouge {

struct SeriesSpec {
  std::string name;  // becomes /series/<name>; unique in a run
  std::string unit;  // SI unit text
  std::string doc;
};

class Measurement : public Component {
 public:
  // Called after the engines' setup: find columns and published quantities.
  virtual void setup(const Scene&) {}
  // The series this measurement produces (fixed after setup).
  virtual std::vector<SeriesSpec> series() const = 0;
  // Writes one value per series into out[0..series().size()).
  virtual void sample(const Scene&, double* out) const = 0;
};

}  // namespace gouge
