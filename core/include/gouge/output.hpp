// The run's HDF5 file (layout in docs/output.md):
//   /series/<name>       extendable 1-D double datasets of equal length
//   /snapshots/<n>/...   particle (and contact) columns at a step
//   /parameters/...      every component's resolved parameters (SI) as attributes
//   /derived             derived numbers (dt/dt_crit, κ, I, ...)
//   /timing              wall seconds per engine
//   root attributes      scene text, resolved scene, version, commit, threads, wall time, status
//
// Crash safety: between flushes the file on disk is never touched. Samples
// are buffered in memory and written, with everything else, only inside
// flush(); so a run killed at any other moment leaves the file exactly as the
// last flush left it, readable, with every sample up to that flush.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gouge/h5.hpp"
#include "gouge/simulation.hpp"

namespace gouge {

class H5Output {
 public:
  // Creates the file (or, when resuming, reopens it and truncates the series
  // to `keep_samples` rows and drops snapshots from `keep_snapshots` on).
  H5Output(const std::string& path, const Simulation& sim, std::int64_t keep_samples = -1,
           std::int64_t keep_snapshots = -1);
  ~H5Output();
  // What the resuming constructor requires of the file, checked read-only:
  // not held by another process, this scene's series, at least
  // `keep_samples` rows each. Throws Error and changes nothing.
  static void check_resumable(const std::string& path, const Simulation& sim, std::int64_t keep_samples);
  H5Output(const H5Output&) = delete;
  H5Output& operator=(const H5Output&) = delete;

  void append(const std::vector<double>& row);  // buffered
  // The only time the file is written: the buffered rows and, with `snap`,
  // a snapshot of that scene, after reserving the disk space they may need.
  void flush(double wall_seconds, const Scene* snap = nullptr);
  void snapshot(const Scene& scene, double wall_seconds);  // a flush with a snapshot
  void close(double wall_seconds, const std::string& status);
  // A root attribute recording where the run came from ("branched_from").
  void provenance(const std::string& key, const std::string& value);
  void provenance(const std::string& key, std::int64_t value);

  std::int64_t samples() const { return written_ + static_cast<std::int64_t>(buffer_.size() / width_); }
  std::int64_t snapshots() const { return snapshots_; }
  const std::string& path() const { return path_; }

 private:
  static constexpr std::size_t kSeriesChunk = 1024;  // rows per HDF5 chunk of a series
  void write_header();
  void write_snapshot(const Scene& scene);
  std::uint64_t flush_bytes(const Scene* snap) const;
  std::string path_;
  const Simulation& sim_;
  h5::Id file_;
  std::vector<h5::Id> series_;
  std::vector<SeriesSpec> specs_;
  std::size_t width_ = 0;
  std::vector<double> buffer_;  // row-major, width_ per row
  std::int64_t written_ = 0;
  std::int64_t snapshots_ = 0;
  bool closed_ = false;
  std::uint64_t reserved_end_ = 0;  // blocks reserved beyond the end (h5::reserve_space)
};

// Writes `params` as attributes of `group` (values in SI, plus "<name>.unit").
void write_params(hid_t group, const Params& params);

}  // namespace gouge
