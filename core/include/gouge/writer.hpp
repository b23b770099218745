// Writers produce outputs besides the core HDF5 file (CSV series, VTK, ...).
// They see the scene as const.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gouge/component.hpp"
#include "gouge/measurement.hpp"
#include "gouge/scene.hpp"

namespace gouge {

struct RunInfo {
  std::string scene_path;
  std::string output_path;              // the HDF5 file
  std::vector<SeriesSpec> series;       // columns of every sample row, time and step first
  std::int64_t resumed_samples = -1;    // >= 0 when resuming: keep this many rows already written
};

class Writer : public Component {
 public:
  virtual void open(const Scene&, const RunInfo&) = 0;
  virtual void write_sample(const Scene&, const std::vector<double>& row) = 0;
  virtual void write_snapshot(const Scene&, std::int64_t /*index*/) {}
  virtual void flush() {}
  virtual void close() = 0;
};

}  // namespace gouge
