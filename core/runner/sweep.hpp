// `gouge sweep`: many cases of one scene, each a separate `gouge run`
// process, resumable from per-case status files, with -j, MPI-rank and
// Slurm job-array modes. The format and the rules are in docs/sweeps.md.
#pragma once

#include <string>
#include <vector>

#include "gouge/config.hpp"
#include "gouge/error.hpp"

namespace gouge::sweep {

// One `--set` of a case: the key path, its value as shown in names, the
// index and status files, the assignment passed to `gouge run --set`, and
// where the sweep file wrote it (errors from `gouge run` point there).
struct Setting {
  std::string key;
  std::string value;       // flow-YAML text, e.g. "0.1" or "[0 m/s^2, -1.62 m/s^2]"
  std::string assignment;  // "key=value", as given to --set
  SourceLoc loc;
};

struct Case {
  std::size_t index = 0;
  std::string name;                // filesystem-safe, unique
  std::vector<Setting> settings;   // the case's own parameters (grid values or its `set:`)
  std::vector<std::string> args;   // the case's own extra gouge-run arguments
  SourceLoc loc;                   // the explicit case item, or the grid
  bool explicit_case = false;
};

struct Sweep {
  std::string path;         // the sweep file as given
  std::string abs_path;     // absolute
  std::string scene;        // absolute, normalised
  SourceLoc scene_loc;
  std::string output_dir;   // absolute, normalised
  SourceLoc output_loc;
  int threads = 1;
  std::vector<Setting> common;          // `set:`
  std::vector<std::string> args;        // `args:`
  std::vector<std::string> sbatch;      // `sbatch:` extra #SBATCH options
  std::vector<std::string> keys;        // every parameter key of any case, grid keys first (index columns)
  std::vector<Case> cases;
};

// Parses and checks a sweep file; throws InputError naming file:line:column and key.
Sweep load(const std::string& path);

}  // namespace gouge::sweep

namespace gouge::cli {
// `gouge sweep SWEEP.yaml [options]`; argv holds the arguments after "sweep".
int cmd_sweep(int argc, char** argv);
}  // namespace gouge::cli
