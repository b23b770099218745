// The step loop of a run: engines, samples, snapshots, flushes, checkpoints,
// the stability guard, progress, and a clean stop on a signal.
#pragma once

#include <atomic>
#include <functional>
#include <string>

#include "gouge/simulation.hpp"

namespace gouge {

struct Progress {
  double fraction = 0;      // 0..1
  double wall_seconds = 0;  // since this run (or resume) started
  double eta_seconds = -1;  // -1 if unknown
  std::int64_t step = 0;
  double time = 0;
  std::string live_name;  // output.progress series
  double live_value = 0;
  bool final = false;
};

struct RunOutcome {
  enum class Status { Finished, Interrupted, Failed } status = Status::Finished;
  std::string message;  // for Failed: what went wrong
  int signal = 0;       // for Interrupted
  double wall_seconds = 0;
  std::int64_t steps_done = 0;
  // For a stop by the stability guard: where the failed state was written
  // (failed_checkpoint_path); the last good checkpoint is left as it was.
  std::string failed_checkpoint;
  // A resume of a run that had finished: nothing was run or written
  // (message says why).
  bool nothing_to_do = false;
};

struct RunLoopOptions {
  std::string resume;  // checkpoint to resume from; "" = fresh run
  // Checkpoint of another run to branch from (checkpoint.hpp, LoadMode::
  // Branch): a new output starting from that state. Exclusive with resume.
  std::string from;
  // Refuse to start a fresh run (or a branch) whose output file exists. By
  // default a fresh run replaces an existing output that no other process
  // holds (h5::create_file refuses one that is held).
  bool no_clobber = false;
  const std::atomic<int>* stop_signal = nullptr;  // nonzero: finish the step, checkpoint, stop
  std::function<void(const Progress&)> on_progress;  // called about every progress_interval
  double progress_interval = 1.0;                     // s of wall time
};

// "out/x.failed.ckpt.h5" for "out/x.ckpt.h5": the failed state of a run the
// stability guard stopped, kept apart from the last good checkpoint.
std::string failed_checkpoint_path(const std::string& checkpoint);

// Runs `sim` to its end (or a signal, or a failure), writing the HDF5 output,
// writers' outputs and checkpoints. Never leaves the output unflushed.
RunOutcome run_simulation(Simulation& sim, const RunLoopOptions& options);

}  // namespace gouge
