// A simulation built from a scene file: plugins loaded, particles generated,
// the engine list built and validated, measurements and writers ready.
// The step loop with output and checkpoints is in run_loop.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gouge/config.hpp"
#include "gouge/engine.hpp"
#include "gouge/generator.hpp"
#include "gouge/measurement.hpp"
#include "gouge/params.hpp"
#include "gouge/plugin_loader.hpp"
#include "gouge/scene.hpp"
#include "gouge/stability_guard.hpp"
#include "gouge/writer.hpp"

namespace gouge {

struct LoadOptions {
  std::vector<std::string> overrides;  // --set key.path=value
  std::string output;                  // -o: overrides output.file
  int threads = 0;                     // --threads: overrides run.threads when > 0
};

template <class T>
struct Slot {
  std::string type, label, plugin;
  SourceLoc loc;
  Params params;
  std::unique_ptr<T> object;
};
using GeneratorSlot = Slot<Generator>;
struct MeasurementSlot : Slot<Measurement> {
  std::vector<SeriesSpec> series;
};
using WriterSlot = Slot<Writer>;

struct RunSettings {
  std::optional<std::int64_t> steps;
  std::optional<double> end_time;  // s
  int threads = 1;
  std::int64_t guard_every = 100;  // steps between stability checks (stability_guard.hpp)
  GuardSettings guard;
};

struct OutputSettings {
  std::string file;        // HDF5 output
  std::string checkpoint;  // checkpoint file
  std::int64_t every = 100;           // steps between series samples
  std::int64_t snapshot_every = 0;    // steps between snapshots; 0: first and last only
  bool snapshot_contacts = true;
  double flush_interval = 60.0;       // s of wall time
  double checkpoint_interval = 1800;  // s of wall time
  std::string progress;               // series shown live
};

class Simulation {
 public:
  // Loads, builds and validates everything; throws InputError/Error.
  Simulation(const std::string& scene_path, const LoadOptions& options, PluginManager& plugins);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  Scene scene;
  SceneSource source;
  std::string resolved_yaml;  // the merged scene after --set, as YAML
  Params core;                // the top-level parameters
  std::vector<std::string> plugin_names;
  // What the scene loads with but probably not as meant (an engine without
  // effect, engines_without_effect()); `gouge check` and `gouge run` print them.
  std::vector<std::string> warnings;
  std::vector<GeneratorSlot> generators;
  std::vector<EngineSlot> engines;
  std::vector<MeasurementSlot> measurements;
  std::vector<WriterSlot> writers;
  RunSettings run;
  OutputSettings output;

  // What a run cost, for benchmarks (validation/bench/): wall time inside
  // step() (all engines, this process's steps only, resumed runs included),
  // and resident memory at the end of stepping and at its peak (bytes).
  struct Cost {
    double stepping_seconds = 0.0;
    std::int64_t steps = 0;
    std::int64_t rss_bytes = 0, peak_rss_bytes = 0;
  } cost;

  // Advances one step: every live engine whose `every` divides the step, then
  // time += dt, step += 1.
  void step();
  bool finished() const;
  double progress() const;  // 0..1
  // Columns of a sample row: time, step, then every measurement's series.
  std::vector<SeriesSpec> series() const;
  void sample(std::vector<double>& row) const;
  // The stability guard (stability_guard.hpp): throws GuardError naming the
  // cause of a blow-up (non-finite state, dt above critical, overlap, energy
  // runaway).
  void guard();
  Report derived() const;

  // The smallest critical timestep any engine reports (+inf if none).
  double critical_timestep() const;

  // What must match between a checkpoint and the scene resuming it: plugins,
  // domain, time, particle sources and engines, as SI values. `for_branch`:
  // what must match for a run branching from it (`--from`): the same, less
  // the parameters declared branchable (velocity program, healing law, ...).
  std::string state_defining_yaml(bool for_branch = false, bool skip_defaulted = false) const;
  // `state` (a checkpoint's scene_state) without the lines of this scene's
  // speed settings, which gouge wrote there until they were marked as such
  // (ParamDecl::speed_only): what an older checkpoint is compared by.
  std::string without_speed_settings(const std::string& state) const;

 private:
  void build(PluginManager& plugins, const LoadOptions& options);
  // build()'s phases, in order.
  void load_plugins(PluginManager& plugins);
  void read_settings(const LoadOptions& options);
  void make_particles(PluginManager& plugins);
  void make_engines(PluginManager& plugins);
  void choose_timestep();
  void make_outputs(PluginManager& plugins);
  StabilityGuard guard_;
};

// The core's own top-level scene keys (for `gouge describe scene`).
const ParamList& scene_params();
// Components the core provides itself (the `inline` particle list).
const std::vector<ComponentSpec>& builtin_components();

}  // namespace gouge
