// The basic measurements: kinetic energy and momentum of a group, a probe on
// one particle, and any quantity an engine publishes.
#pragma once

#include "gouge/measurement.hpp"

namespace gouge::basic {

// Group selection shared by the measurements here: "" = all particles.
std::int32_t resolve_group(const Params& p, const Scene& s);

class KineticEnergy final : public Measurement {
 public:
  static const ParamList& params();
  KineticEnergy(const Params& p, const Scene& s);
  std::vector<SeriesSpec> series() const override;
  void sample(const Scene& s, double* out) const override;

 private:
  std::string prefix_;
  std::int32_t group_;
};

class Probe final : public Measurement {
 public:
  static const ParamList& params();
  Probe(const Params& p, const Scene& s);
  std::vector<SeriesSpec> series() const override;
  void sample(const Scene& s, double* out) const override;

 private:
  std::string prefix_;
  std::size_t index_;  // uid
  mutable std::size_t row_ = 0;  // its row, found again after a re-sort
  mutable std::uint64_t row_generation_ = ~std::uint64_t{0};
};

class QuantitySampler final : public Measurement {
 public:
  static const ParamList& params();
  QuantitySampler(const Params& p, const Scene& s);
  void setup(const Scene& s) override;
  std::vector<SeriesSpec> series() const override;
  void sample(const Scene& s, double* out) const override;

 private:
  Params params_;
  std::vector<std::string> names_;
  std::vector<std::size_t> ids_;
  std::vector<SeriesSpec> specs_;
};

}  // namespace gouge::basic
