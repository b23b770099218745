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
  // The files this writer will write (absolute, or relative to the working
  // directory), from its parameters and `info` alone: it opens nothing. The
  // runner refuses, before anything is written, a file that is an input (a
  // scene, a packing, the checkpoint) or another output. A writer that
  // writes no file returns {}.
  virtual std::vector<std::string> files(const RunInfo&) const = 0;
  // On a resume (info.resumed_samples >= 0), throw Error if open() would
  // refuse (a file missing, other columns, too few rows), changing nothing.
  // Every writer is checked before any writer opens, so one writer's
  // refusal never leaves another's file already rewritten.
  virtual void check_resume(const RunInfo&) const {}
  virtual void open(const Scene&, const RunInfo&) = 0;
  virtual void write_sample(const Scene&, const std::vector<double>& row) = 0;
  virtual void write_snapshot(const Scene&, std::int64_t /*index*/) {}
  virtual void flush() {}
  virtual void close() = 0;
};

}  // namespace gouge
