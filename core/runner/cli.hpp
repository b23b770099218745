// The `gouge` command line: subcommands and their shared helpers.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "gouge/component.hpp"

namespace gouge {
class Simulation;
}

namespace gouge::cli {

struct Args {
  std::string command;
  std::vector<std::string> positional;
  std::string output;
  std::string resume;
  std::string from;  // --from: branch from another run's checkpoint
  int threads = 0;
  std::vector<std::string> sets;
  bool json = false;
  bool quiet = false;
  bool json_progress = false;  // run: progress as JSON lines on stderr
  bool no_clobber = false;
  long long contracts = 0;  // check: steps to run with the contract check (0: none)
  long long every = 0;      // export-vtk: every K-th snapshot (0: all)
};

// The instruction set this build targets (GOUGE_SIMD) that the CPU lacks,
// or null.
inline const char* missing_simd() {
#if defined(__x86_64__) && (defined(__AVX2__) || defined(__AVX512F__))
  __builtin_cpu_init();
#if defined(__AVX512F__)
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512dq") || !__builtin_cpu_supports("avx512vl") ||
      !__builtin_cpu_supports("avx512bw"))
    return "AVX-512 (F, DQ, VL, BW)";
#endif
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma") || !__builtin_cpu_supports("bmi2"))
    return "AVX2 (with FMA and BMI2)";
#endif
  return nullptr;
}

// Exit codes.
inline constexpr int kOk = 0;
inline constexpr int kFailed = 1;      // the run failed (e.g. a blow-up)
inline constexpr int kBadInput = 2;    // bad command line, scene, checkpoint

int cmd_run(const Args& a);
int cmd_check(const Args& a);
int cmd_plugins(const Args& a);
int cmd_describe(const Args& a);
int cmd_describe_json(const Args& a);  // describe_json.cpp
int cmd_export_vtk(const Args& a);     // export_vtk.cpp
int cmd_plot(int argc, char** argv);   // plot.cpp: the arguments after `plot`

// The engine of component c as `gouge describe` shows its contract (from its
// example, or its defaults with placeholders); `how` says which.
std::unique_ptr<Component> build_for_contract(const ComponentSpec& c, Scene& scratch, std::string& how);

// `gouge check --json`: the loaded scene as JSON (check_json.cpp).
void print_setup_json(std::ostream& out, const Simulation& sim);

// A string as the inside of a JSON string literal.
std::string json_escape(const std::string& s);

}  // namespace gouge::cli
