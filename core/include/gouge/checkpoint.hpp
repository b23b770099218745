// Versioned restart files. A checkpoint holds everything a run needs to go on
// exactly where it stopped: every checkpointed particle and contact column
// (plugin columns included), groups, cell, time, step, dt, published
// quantities, each engine's own state, and how far the output file had got.
// Files are written to "<path>.tmp" and renamed, so a crash mid-write never
// destroys the previous checkpoint.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gouge/simulation.hpp"

namespace gouge {

// 2: flat walls, engine wall seconds, the stop request, SI scene state.
// 3: particles carry `uid` and may be stored in any row order (the
//    collider's spatial sort); the contact energy scratch columns are gone.
// 4: particle forces (fx, fy, torque) are stored, and the state a branch
//    must match (`scene_state_branch`, for `gouge run --from`).
inline constexpr std::int64_t kCheckpointVersion = 4;

// Named arrays an engine saves for an exact restart.
class StateStore {
 public:
  void put(const std::string& key, std::vector<double> v) { real_[key] = std::move(v); }
  void put(const std::string& key, std::vector<std::int64_t> v) { ints_[key] = std::move(v); }
  const std::vector<double>& real(const std::string& key) const;
  const std::vector<std::int64_t>& ints(const std::string& key) const;
  bool has(const std::string& key) const { return real_.count(key) || ints_.count(key); }
  const std::map<std::string, std::vector<double>>& reals() const { return real_; }
  const std::map<std::string, std::vector<std::int64_t>>& integers() const { return ints_; }

 private:
  std::map<std::string, std::vector<double>> real_;
  std::map<std::string, std::vector<std::int64_t>> ints_;
};

struct CheckpointInfo {
  std::int64_t samples = 0;    // series rows in the output when it was written
  std::int64_t snapshots = 0;  // snapshots in the output
};

void write_checkpoint(const std::string& path, const Simulation& sim, const CheckpointInfo& info);

// Resume: the same scene goes on where it stopped (the output file too).
// Branch: a new run starts from the saved state under a scene that may
// differ in its branchable parameters (ParamDecl::may_branch: the velocity
// program, the healing law, ...), writing a new output; the physical state
// (particles, contacts and their history, engine states, clocks) is carried
// over bit for bit, then every engine's branch() restarts its plan.
enum class LoadMode { Resume, Branch };

// Restores the state into `sim`. Throws InputError naming the checkpoint file
// and the first thing that does not match (for a branch: the parameter).
CheckpointInfo read_checkpoint(const std::string& path, Simulation& sim, LoadMode mode = LoadMode::Resume);

}  // namespace gouge
