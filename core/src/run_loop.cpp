#include "gouge/run_loop.hpp"

#include <chrono>
#include <filesystem>

#include "gouge/checkpoint.hpp"
#include "gouge/error.hpp"
#include "gouge/memory.hpp"
#include "gouge/output.hpp"

namespace gouge {

std::string failed_checkpoint_path(const std::string& checkpoint) {
  std::filesystem::path p(checkpoint);
  std::string stem = p.stem().string();  // "x.ckpt" for x.ckpt.h5
  const std::string tail = ".ckpt";
  if (stem.size() > tail.size() && stem.compare(stem.size() - tail.size(), tail.size(), tail) == 0)
    stem.resize(stem.size() - tail.size());
  return (p.parent_path() / (stem + ".failed.ckpt.h5")).string();
}

// Outputs must not overwrite an input or each other: `-o` given the scene
// file, an included base, the packing or the checkpoint being resumed, an
// output.checkpoint equal to output.file, or a writer's file (CSV, packing
// text) equal to any of these or to another writer's, would replace one
// file with another. Checked before any file is opened for writing.
namespace {
// The files a run writes besides its output: the checkpoint and every
// writer's, each with the scene key that names it in a message.
std::vector<std::pair<std::string, std::string>> written_files(const Simulation& sim, const RunInfo& info) {
  std::vector<std::pair<std::string, std::string>> files = {{"output.checkpoint", sim.output.checkpoint}};
  for (std::size_t i = 0; i < sim.writers.size(); ++i)
    for (const auto& f : sim.writers[i].object->files(info))
      files.emplace_back("output.writers." + std::to_string(i) + " (" + sim.writers[i].type + ")", f);
  return files;
}

void refuse_clashing_outputs(const Simulation& sim, const RunLoopOptions& opt, const RunInfo& info) {
  namespace fs = std::filesystem;
  auto key = [](const std::string& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(fs::absolute(p), ec);
    return (ec ? fs::absolute(p).lexically_normal() : c).string();
  };
  std::vector<std::pair<std::string, std::string>> inputs;  // what, path
  for (const auto& [path, text] : sim.source.files) inputs.emplace_back("a scene file", path);
  for (const auto& g : sim.generators)
    for (const auto& [name, path] : g.params.paths())
      inputs.emplace_back("the " + g.type + " particle source's " + name, path);
  if (!opt.resume.empty()) inputs.emplace_back("the checkpoint being resumed", opt.resume);
  if (!opt.from.empty()) inputs.emplace_back("the checkpoint branched from", opt.from);
  std::vector<std::pair<std::string, std::string>> outputs = {{"output.file", sim.output.file}};
  for (auto& f : written_files(sim, info)) outputs.push_back(std::move(f));
  for (const auto& [okey, opath] : outputs) {
    for (const auto& [what, ipath] : inputs)
      // A resumed run rewrites its own checkpoint (atomically): that one is fine.
      if (key(opath) == key(ipath) && !(okey == "output.checkpoint" && ipath == opt.resume))
        throw Error(okey + " '" + opath + "' is " + what + " ('" + ipath + "'): refusing to overwrite an input");
  }
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (key(outputs[i].second) == key(outputs[j].second))
        throw Error(outputs[i].first + " and " + outputs[j].first + " are the same file '" + outputs[i].second +
                    "': one would replace the other");
}

// The directories of the checkpoint and of the writers' files are made (or
// found unmakeable) now, before anything is written, not at the first
// checkpoint of a long run or after the output was created. (H5Output makes
// the output file's.)
void make_output_directories(const Simulation& sim, const RunInfo& info) {
  namespace fs = std::filesystem;
  for (const auto& [what, path] : written_files(sim, info)) {
    const fs::path dir = fs::absolute(path).parent_path();
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
      throw Error("cannot create the directory of " + what + " '" + path + "': " +
                  (ec ? ec.message() : std::string("not a directory")));
  }
}

}  // namespace

RunOutcome run_simulation(Simulation& sim, const RunLoopOptions& opt) {
  RunInfo info;
  info.scene_path = sim.source.path;
  info.output_path = sim.output.file;
  info.series = sim.series();
  refuse_clashing_outputs(sim, opt, info);
  if (opt.no_clobber && opt.resume.empty() && std::filesystem::exists(sim.output.file))
    throw Error("output '" + sim.output.file + "' exists and --no-clobber was given: not replacing it");
  make_output_directories(sim, info);
  RunOutcome out;
  const auto t_start = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(); };

  std::int64_t keep_samples = -1, keep_snapshots = -1;
  if (!opt.resume.empty() && !opt.from.empty()) throw Error("give either a checkpoint to resume or one to branch from");
  if (!opt.resume.empty()) {
    CheckpointInfo ci = read_checkpoint(opt.resume, sim);
    keep_samples = ci.samples;
    keep_snapshots = ci.snapshots;
    // A run that had already finished (its program ended, or it reached
    // run.steps / run.time) has nothing to resume: leave its output exactly
    // as it is, rather than append a duplicate last sample and flip its
    // status. Extending run.steps or run.time makes it resumable again.
    if (sim.finished()) {
      out.nothing_to_do = true;
      out.message = "the run had already finished at step " + std::to_string(sim.scene.step) +
                    (sim.scene.stop_request.empty() ? "" : " (" + sim.scene.stop_request + ")") +
                    ": its output is left as it is; extend run.steps or run.time to go on, or branch with --from";
      return out;
    }
  }
  if (!opt.from.empty()) read_checkpoint(opt.from, sim, LoadMode::Branch);  // a fresh output from that state
  const std::int64_t first_step = sim.scene.step;
  info.resumed_samples = keep_samples;
  // A refused resume must change nothing. Reopening the output truncates
  // it to the checkpoint and marks it resumed, so when resuming, check it
  // read-only first and let the writers (a CSV that must exist, say) refuse
  // before it is touched. A fresh run opens the output first: its lock
  // check keeps the writers from overwriting another run's files.
  const bool resuming = keep_samples >= 0;
  if (resuming) {
    H5Output::check_resumable(sim.output.file, sim, keep_samples);
    // Every writer may refuse before any rewrites its file.
    for (auto& w : sim.writers) w.object->check_resume(info);
    for (auto& w : sim.writers) w.object->open(sim.scene, info);
  }
  H5Output h5out(sim.output.file, sim, keep_samples, keep_snapshots);
  if (!opt.from.empty()) {
    h5out.provenance("branched_from", std::filesystem::absolute(opt.from).string());
    h5out.provenance("branched_at_step", static_cast<std::int64_t>(first_step));
  }
  if (!resuming)
    for (auto& w : sim.writers) w.object->open(sim.scene, info);

  std::size_t live = static_cast<std::size_t>(-1);
  for (std::size_t i = 0; i < info.series.size(); ++i)
    if (info.series[i].name == sim.output.progress) live = i;

  std::vector<double> row;
  std::int64_t last_sample_step = -1;
  auto take_sample = [&] {
    sim.sample(row);
    h5out.append(row);
    for (auto& w : sim.writers) w.object->write_sample(sim.scene, row);
    last_sample_step = sim.scene.step;
  };
  auto take_snapshot = [&] {
    h5out.snapshot(sim.scene, wall());
    for (auto& w : sim.writers) w.object->write_snapshot(sim.scene, h5out.snapshots() - 1);
  };
  auto flush_all = [&] {
    h5out.flush(wall());
    for (auto& w : sim.writers) w.object->flush();
  };
  auto checkpoint = [&] {
    flush_all();  // the checkpoint records how far the output got: flush first
    write_checkpoint(sim.output.checkpoint, sim, CheckpointInfo{h5out.samples(), h5out.snapshots()});
  };

  double last_flush = 0, last_ckpt = 0, last_progress = -1e9;
  auto report = [&](bool final) {
    if (!opt.on_progress) return;
    Progress p;
    p.fraction = sim.progress();
    p.wall_seconds = wall();
    double done = static_cast<double>(sim.scene.step - first_step);
    if (done > 0 && p.fraction < 1.0) {
      double start_frac = 0.0;
      // ETA from the rate of this run (a resumed run starts part way).
      if (sim.run.steps && *sim.run.steps > 0)
        start_frac = static_cast<double>(first_step) / static_cast<double>(*sim.run.steps);
      double rate = (p.fraction - start_frac) / p.wall_seconds;
      if (rate > 0) p.eta_seconds = (1.0 - p.fraction) / rate;
    }
    p.step = sim.scene.step;
    p.time = sim.scene.time;
    if (live < row.size()) {
      p.live_name = sim.output.progress;
      p.live_value = row[live];
    }
    p.final = final;
    opt.on_progress(p);
  };

  try {
    sim.guard();  // fresh or resumed: the guard's energy reference
    if (keep_samples < 0) {  // a fresh run records its initial state
      take_sample();
      take_snapshot();
      flush_all();
    }
    while (!sim.finished()) {
      if (opt.stop_signal && opt.stop_signal->load() != 0) {
        out.status = RunOutcome::Status::Interrupted;
        out.signal = opt.stop_signal->load();
        break;
      }
      sim.step();
      const std::int64_t s = sim.scene.step;
      // After the first step too: the springs of initial overlaps (guard).
      if (s % sim.run.guard_every == 0 || s == first_step + 1) sim.guard();
      if (s % sim.output.every == 0) take_sample();
      if (sim.output.snapshot_every > 0 && s % sim.output.snapshot_every == 0) take_snapshot();
      double w = wall();
      if (w - last_flush >= sim.output.flush_interval) {
        flush_all();
        last_flush = w;
      }
      if (w - last_ckpt >= sim.output.checkpoint_interval) {
        checkpoint();
        last_ckpt = w;
      }
      if (w - last_progress >= opt.progress_interval) {
        report(false);
        last_progress = w;
      }
    }
    sim.cost.rss_bytes = resident_bytes();  // at the end of stepping, before the final outputs
    if (out.status == RunOutcome::Status::Finished) {
      sim.guard();
      if (last_sample_step != sim.scene.step) take_sample();
      if (sim.output.snapshot_every == 0 || sim.scene.step % sim.output.snapshot_every != 0) take_snapshot();
    }
    checkpoint();
  } catch (const GuardError& e) {
    // A blow-up: keep the last good checkpoint, record the failed state in the
    // output (a last sample and snapshot, to see what went wrong) and in a
    // separate checkpoint beside the good one, for a post-mortem.
    out.status = RunOutcome::Status::Failed;
    out.message = e.what();
    try {
      if (last_sample_step != sim.scene.step) take_sample();
      take_snapshot();
      flush_all();
      out.failed_checkpoint = failed_checkpoint_path(sim.output.checkpoint);
      write_checkpoint(out.failed_checkpoint, sim, CheckpointInfo{h5out.samples(), h5out.snapshots()});
    } catch (const std::exception& e2) {
      out.message += std::string(" (and writing the failed state failed: ") + e2.what() + ")";
      out.failed_checkpoint.clear();
    }
  } catch (const std::exception& e) {
    out.status = RunOutcome::Status::Failed;
    out.message = e.what();
    // Keep what was measured up to the failure; do not overwrite the last good
    // checkpoint with a broken state.
    try {
      flush_all();
    } catch (const std::exception&) {
    }
  }
  out.wall_seconds = wall();
  sim.cost.peak_rss_bytes = peak_resident_bytes();
  out.steps_done = sim.scene.step - first_step;
  report(true);
  std::string status = out.status == RunOutcome::Status::Finished
                           ? (sim.scene.stop_request.empty() ? "finished" : "finished: " + sim.scene.stop_request)
                       : out.status == RunOutcome::Status::Interrupted ? "interrupted by signal " + std::to_string(out.signal)
                                                                       : "failed: " + out.message;
  // Closing writes the last rows and the status, so it can fail too (a full
  // disk): the run has then failed, whatever it was before, and the message
  // keeps the first cause. The samples flushed before stay readable.
  auto closing_failed = [&](const std::exception& e) {
    if (out.status == RunOutcome::Status::Failed) {
      if (out.message != e.what()) out.message += std::string(" (and closing the output failed: ") + e.what() + ")";
    } else {
      out.status = RunOutcome::Status::Failed;
      out.message = e.what();
    }
  };
  try {
    h5out.close(out.wall_seconds, status);
  } catch (const std::exception& e) {
    closing_failed(e);
  }
  for (auto& w : sim.writers) {
    try {
      w.object->close();
    } catch (const std::exception& e) {
      closing_failed(e);
    }
  }
  return out;
}

}  // namespace gouge
