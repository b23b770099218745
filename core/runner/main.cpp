// gouge: run, check and describe 2D DEM scenes. See `gouge --help`.
#include <malloc.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "cli.hpp"
#include "sweep.hpp"
#include "gouge/error.hpp"
#include "gouge/h5.hpp"
#include "gouge/version.hpp"

namespace {

const char* kUsage =
    "usage:\n"
    "  gouge run SCENE.yaml [-o OUT.h5] [--threads N] [--set key.path=value ...] [--resume CHECKPOINT | --from CHECKPOINT] [--no-clobber] [--quiet]\n"
    "            [--json-progress]   (progress as one JSON object per line on stderr, for scripts)\n"
    "  gouge check SCENE.yaml [--set key.path=value ...] [--contracts STEPS]   (STEPS steps, each engine's writes\n"
    "                                    checked against its contract; no output written)\n"
    "  gouge check SCENE.yaml --json     (the loaded scene: engines, contracts, series, derived numbers)\n"
    "  gouge sweep SWEEP.yaml [-j N] [--mpi] [--slurm [FILE]] [--case K] [--list] [--dry-run]   (docs/sweeps.md)\n"
    "  gouge export-vtk OUT.h5 [-o DIR] [--every K]   (the run's snapshots as ParaView files: DIR/particles.pvd,\n"
    "                                    contacts.pvd; default DIR: OUT_vtk)\n"
    "  gouge plot OUT.h5 [MORE.h5 ...] [SERIES ...] [--against shear_strain|time|step] [-o FILE.png]\n"
    "  gouge plot --particles OUT.h5 [--snapshot K] [--color vx|theta|group] [-o FILE.png]\n"
    "  gouge plugins [--json]\n"
    "  gouge describe NAME       (an engine, measurement, writer, generator, plugin, or 'scene')\n"
    "  gouge describe [NAME] --json   (every component's parameters and contract, or NAME's)\n"
    "  gouge --version | --help\n"
    "\n"
    "Plugins are found in $GOUGE_PLUGIN_PATH, then next to the gouge binary (../lib/gouge/plugins).\n"
    "Exit status: 0 done, 1 run failed, 2 bad input, 128+N stopped by signal N (checkpoint written).\n";

[[noreturn]] void usage_error(const std::string& msg) {
  std::fprintf(stderr, "gouge: %s\n\n%s", msg.c_str(), kUsage);
  std::exit(gouge::cli::kBadInput);
}

}  // namespace

int main(int argc, char** argv) {
  // Arrays above 256 KiB (the particle and contact columns, the collider's
  // scratch at a rebuild) come from mmap and go back to the system when
  // freed. glibc would otherwise raise this threshold after the first large
  // free and keep every rebuild's freed scratch resident.
  mallopt(M_MMAP_THRESHOLD, 256 * 1024);
  // A full disk or a file-size limit must end a run with a message, not a
  // crash: HDF5's exit-time close crashes on a file whose close failed
  // (h5.hpp), and a file-size limit (ulimit -f) would kill the process with
  // SIGXFSZ instead of failing the write with EFBIG.
  gouge::h5::no_close_at_exit();
  std::signal(SIGXFSZ, SIG_IGN);

  // A build for AVX2 or AVX-512 (GOUGE_SIMD) on a CPU without it: say so
  // rather than die of an illegal instruction in the first kernel.
  if (const char* missing = gouge::cli::missing_simd()) {
    std::fprintf(stderr, "gouge: this build targets %s (GOUGE_SIMD=%s) and this CPU lacks %s; rebuild with -DGOUGE_SIMD=sse2\n",
                 GOUGE_SIMD_NAME, GOUGE_SIMD_NAME, missing);
    return gouge::cli::kFailed;
  }
  using namespace gouge::cli;
  Args a;
  if (argc < 2) usage_error("no command given");
  a.command = argv[1];
  // `sweep` parses its own options (there -j is the number of cases at once).
  if (a.command == "sweep") return cmd_sweep(argc - 2, argv + 2);
  // `plot` is the Python package's command: its options are its own.
  if (a.command == "plot") {
    try {
      return cmd_plot(argc - 2, argv + 2);
    } catch (const gouge::Error& e) {
      std::fprintf(stderr, "gouge: error: %s\n", e.what());
      return kFailed;
    }
  }
  if (a.command == "--help" || a.command == "-h" || a.command == "help") {
    std::fputs(kUsage, stdout);
    return kOk;
  }
  if (a.command == "--version") {
    std::printf("gouge %s (commit %s, %s)\n", GOUGE_VERSION, gouge::git_commit(), GOUGE_SIMD_NAME);
    return kOk;
  }
  for (int i = 2; i < argc; ++i) {
    std::string s = argv[i];
    auto value = [&](const char* opt) -> std::string {
      if (i + 1 >= argc) usage_error(std::string(opt) + " needs a value");
      if (argv[i + 1][0] == '\0') usage_error(std::string(opt) + " was given an empty value");
      return argv[++i];
    };
    if (s == "-o" || s == "--output") a.output = value("-o");
    else if (s == "--resume") a.resume = value("--resume");
    else if (s == "--from") a.from = value("--from");
    else if (s == "--set") a.sets.push_back(value("--set"));
    else if (s.rfind("--set=", 0) == 0) a.sets.push_back(s.substr(6));
    else if (s == "--threads" || s == "-j") {
      std::string v = value("--threads");
      char* end = nullptr;
      long n = std::strtol(v.c_str(), &end, 10);
      if (*end || n < 1 || n > 1024) usage_error("--threads needs a whole number from 1 to 1024, got '" + v + "'");
      a.threads = static_cast<int>(n);
    } else if (s == "--contracts") {
      std::string v = value("--contracts");
      char* end = nullptr;
      long long n = std::strtoll(v.c_str(), &end, 10);
      if (*end || n < 1 || n > 100000000) usage_error("--contracts needs a number of steps from 1 to 1e8, got '" + v + "'");
      a.contracts = n;
    } else if (s == "--every") {
      std::string v = value("--every");
      char* end = nullptr;
      long long n = std::strtoll(v.c_str(), &end, 10);
      if (*end || n < 1) usage_error("--every needs a whole number of snapshots >= 1, got '" + v + "'");
      a.every = n;
    } else if (s == "--json") a.json = true;
    else if (s == "--json-progress") a.json_progress = true;
    else if (s == "--quiet" || s == "-q") a.quiet = true;
    else if (s == "--no-clobber") a.no_clobber = true;
    else if (s.size() > 1 && s[0] == '-') usage_error("unknown option '" + s + "'");
    else a.positional.push_back(s);
  }
  try {
    if (a.command == "run" || a.command == "check") {
      if (a.positional.size() != 1) usage_error("'" + a.command + "' takes exactly one scene file");
      if (a.contracts && a.command != "check") usage_error("--contracts is an option of 'gouge check'");
      if (!a.resume.empty() && !a.from.empty())
        usage_error("--resume continues a run, --from branches a new one from another's state: give one");
      return a.command == "run" ? cmd_run(a) : cmd_check(a);
    }
    if (a.command == "plugins") return cmd_plugins(a);
    if (a.command == "export-vtk") {
      if (a.positional.size() != 1) usage_error("'export-vtk' takes exactly one output file");
      return cmd_export_vtk(a);
    }
    if (a.command == "describe") {
      if (a.positional.size() > 1 || (a.positional.empty() && !a.json))
        usage_error("'describe' takes one name (or, with --json, none: everything)");
      return cmd_describe(a);
    }
    usage_error("unknown command '" + a.command + "'");
  } catch (const gouge::InputError& e) {
    std::fprintf(stderr, "gouge: error: %s\n", e.what());
    return kBadInput;
  } catch (const gouge::Error& e) {
    std::fprintf(stderr, "gouge: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gouge: internal error: %s\n", e.what());
    return kFailed;
  }
}
