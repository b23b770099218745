// The `gouge` binary as a user runs it: errors with line numbers, plugin
// listing, describe, signals leaving readable files, resume, and independent
// readers (h5dump, h5py) of the output.
#include <gtest/gtest.h>

#include <sstream>

#include <filesystem>

#include <csignal>
#include <cstdio>

#include "gouge/h5.hpp"
#include "gouge/plugin.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

// A scene that runs "forever" (until a signal), flushing often.
const char* kLongScene = R"(plugins: [integrator, body_force, basic_measurements, csv_writer]
time: {dt: 1 us}
particles:
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[0, 0, 1], [5, 0, 1], [10, 0, 1]]}
engines:
  - type: force_resetter
  - type: body_force
    acceleration: [0 m/s^2, -9.81 m/s^2]
  - type: newton
run: {steps: 2000000000}
output:
  every: 1000
  flush_interval: 0.2 s
  measure: [{type: kinetic_energy}]
  writers: [{type: csv_series}]
)";

std::int64_t rows_in(const std::string& file) {
  h5::quiet();
  h5::Id f = h5::open_file(file, false);
  return h5::length(h5::open_group(f, "series"), "step");
}

std::string shell(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  ::pclose(p);
  return out;
}

TEST(Runner, MisspelledKeyFailsWithLineNumberAndSuggestion) {
  test::TempDir dir;
  std::string scene = dir.write("typo.yaml", R"(plugins: [integrator]
time: {dt: 1 ms}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [[0, 0, 0.01]]}
engines:
  - type: force_resetter
  - type: newton
    dampnig: 0.1
run: {steps: 1}
)");
  std::string out;
  int rc = test::run_gouge({"check", scene}, out, dir.file("log"));
  EXPECT_EQ(rc, 2) << out;
  EXPECT_NE(out.find(scene + ":8:5: 'dampnig'"), std::string::npos) << out;
  EXPECT_NE(out.find("did you mean 'damping'?"), std::string::npos) << out;
}

TEST(Runner, CheckPrintsTheResolvedEngineListAndDerivedNumbers) {
  test::TempDir dir;
  std::string scene = dir.write("s.yaml", kLongScene);
  std::string out;
  ASSERT_EQ(test::run_gouge({"check", scene, "--set", "engines.newton.damping=0.3"}, out, dir.file("log")), 0) << out;
  EXPECT_NE(out.find("1. force_resetter  [plugin integrator]"), std::string::npos) << out;
  EXPECT_NE(out.find("3. newton  [plugin integrator]"), std::string::npos) << out;
  EXPECT_NE(out.find("needs the final value of particle.force"), std::string::npos) << out;
  EXPECT_NE(out.find("damping = 0.3"), std::string::npos) << out;
  EXPECT_NE(out.find("scene OK"), std::string::npos) << out;
}

// The contract check (gouge check --contracts): an engine that changes the
// velocities without declaring it is named with the resource and the column;
// the same engine without the undeclared write passes.
TEST(Runner, ContractCheckCatchesAnUndeclaredWriteAndRead) {
  test::TempDir dir;
  const std::string scene = dir.write("c.yaml", R"(plugins: [integrator, body_force, good_test]
time: {dt: 1 ms}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [[0, 0, 0.01], [0.05, 0, 0.01]]}
engines:
  - type: force_resetter
  - type: body_force
    acceleration: [0 m/s^2, -9.81 m/s^2]
  - type: call_counter
    undeclared_write: true
  - type: newton
run: {steps: 100}
)");
  ::setenv("GOUGE_PLUGIN_PATH", GOUGE_TEST_BAD_PLUGIN_DIR, 1);
  std::string out;
  EXPECT_EQ(test::run_gouge({"check", scene, "--contracts", "5"}, out, dir.file("l1")), 1) << out;
  EXPECT_NE(out.find("contracts: 5 steps checked, 1 undeclared write, 0 undeclared reads"), std::string::npos) << out;
  EXPECT_NE(out.find("engine 'call_counter' changed column vx of particles (resource particle.velocity)"),
            std::string::npos)
      << out;
  EXPECT_EQ(test::run_gouge({"check", scene, "--contracts", "5", "--set", "engines.call_counter.undeclared_write=false"},
                            out, dir.file("l2")),
            0)
      << out;
  EXPECT_NE(out.find("0 undeclared writes, 0 undeclared reads"), std::string::npos) << out;
  // A read of particle.position it does not declare: found by nudging x.
  EXPECT_EQ(test::run_gouge({"check", scene, "--contracts", "5", "--set", "engines.call_counter.undeclared_write=false",
                             "--set", "engines.call_counter.undeclared_read=true"},
                            out, dir.file("l4")),
            1)
      << out;
  EXPECT_NE(out.find("0 undeclared writes, 1 undeclared read"), std::string::npos) << out;
  EXPECT_NE(out.find("engine 'call_counter' reads particle.position (nudging it changed column vx of particles)"),
            std::string::npos)
      << out;
  EXPECT_EQ(test::run_gouge({"run", scene, "--contracts", "5"}, out, dir.file("l3")), 2) << out;
  ::unsetenv("GOUGE_PLUGIN_PATH");
}

TEST(Runner, BadCommandLineIsExitCode2WithUsage) {
  test::TempDir dir;
  std::string out;
  EXPECT_EQ(test::run_gouge({"run"}, out, dir.file("l1")), 2);
  EXPECT_NE(out.find("usage:"), std::string::npos);
  EXPECT_EQ(test::run_gouge({"run", "x.yaml", "--threads", "zero"}, out, dir.file("l2")), 2);
  EXPECT_NE(out.find("--threads"), std::string::npos) << out;
  EXPECT_EQ(test::run_gouge({"check", dir.file("missing.yaml")}, out, dir.file("l3")), 2);
  EXPECT_NE(out.find("cannot open scene file"), std::string::npos) << out;
  // An empty value is not silently dropped (`-o ''` used to fall back to the
  // scene's output file).
  EXPECT_EQ(test::run_gouge({"run", "x.yaml", "-o", ""}, out, dir.file("l4")), 2);
  EXPECT_NE(out.find("-o was given an empty value"), std::string::npos) << out;
  // --no-clobber keeps an existing output.
  const std::string scene = dir.write("nc.yaml", kLongScene), out_file = dir.file("nc.h5");
  ASSERT_EQ(test::run_gouge({"run", scene, "-q", "-o", out_file, "--set", "run.steps=10"}, out, dir.file("l6")), 0)
      << out;
  const auto size = std::filesystem::file_size(out_file);
  EXPECT_EQ(test::run_gouge({"run", scene, "-q", "-o", out_file, "--set", "run.steps=10", "--no-clobber"}, out,
                            dir.file("l7")),
            2);
  EXPECT_NE(out.find("--no-clobber"), std::string::npos) << out;
  EXPECT_EQ(std::filesystem::file_size(out_file), size);
  // A directory is not an empty scene.
  EXPECT_EQ(test::run_gouge({"check", dir.path()}, out, dir.file("l5")), 2);
  EXPECT_NE(out.find("is a directory, not a scene file"), std::string::npos) << out;
}

TEST(Runner, PluginsListsEachPluginAsASeparateLibrary) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_gouge({"plugins", "--json"}, out, dir.file("log")), 0) << out;
  for (const char* n : {"integrator", "body_force", "basic_measurements", "csv_writer"})
    EXPECT_NE(out.find(std::string("/gouge_") + n + ".so\""), std::string::npos) << n << "\n" << out;
  EXPECT_NE(out.find("\"abi_version\": " + std::to_string(kPluginAbiVersion)), std::string::npos);
}

TEST(Runner, DescribeShowsParametersWithUnitsDefaultsAndBounds) {
  test::TempDir dir;
  std::string out;
  ASSERT_EQ(test::run_gouge({"describe", "newton"}, out, dir.file("log")), 0) << out;
  EXPECT_NE(out.find("damping  (real)  default: 0  bounds: 0 <= damping <= 1"), std::string::npos) << out;
  EXPECT_NE(out.find("needs the final value of particle.force"), std::string::npos) << out;
  ASSERT_EQ(test::run_gouge({"describe", "body_force"}, out, dir.file("log")), 0) << out;
  EXPECT_NE(out.find("acceleration  (vec2, m/s^2)"), std::string::npos) << out;
  EXPECT_EQ(test::run_gouge({"describe", "newtonn"}, out, dir.file("log")), 2);
  EXPECT_NE(out.find("did you mean 'newton'"), std::string::npos) << out;
}

TEST(Runner, RunnerLinksNoPlugin) {
  std::string out = shell(std::string("ldd ") + GOUGE_TEST_BINARY);
  EXPECT_NE(out.find("libgouge_core"), std::string::npos) << out;
  for (const char* n : {"gouge_integrator", "gouge_body_force", "gouge_basic_measurements", "gouge_csv_writer"})
    EXPECT_EQ(out.find(n), std::string::npos) << out;
}

// SIGTERM: finish the step, write a checkpoint, close the file, exit 128+15.
// Then resume from the checkpoint and finish.
TEST(Runner, SigtermLeavesAReadableFileAndACheckpointThatResumes) {
  test::TempDir dir;
  std::string scene = dir.write("long.yaml", kLongScene);
  std::string out = dir.file("long.h5");
  test::Child c({"run", scene, "-o", out}, dir.file("log"));
  ASSERT_TRUE(test::wait_for([&] { return std::filesystem::exists(dir.file("long.csv")) &&
                                          test::read_text(dir.file("long.csv")).size() > 2000; }, 20));
  c.signal(SIGTERM);
  int rc = c.wait();
  EXPECT_EQ(rc, 128 + SIGTERM) << c.output();
  EXPECT_NE(c.output().find("checkpoint written"), std::string::npos) << c.output();

  h5::quiet();
  std::int64_t rows = rows_in(out);
  EXPECT_GT(rows, 2);
  {
    h5::Id f = h5::open_file(out, false);
    EXPECT_EQ(h5::read_attr_string(f, "status"), "interrupted by signal 15");
  }
  std::string ckpt = dir.file("long.ckpt.h5");
  ASSERT_TRUE(std::filesystem::exists(ckpt));
  std::int64_t stopped_at;
  {
    h5::Id f = h5::open_file(ckpt, false);
    stopped_at = h5::read_attr_int(f, "step");
    EXPECT_EQ(h5::read_attr_int(f, "output_samples"), rows);
  }
  // Resume for 5000 more steps: run.steps is not part of the state, so it may change.
  std::string log;
  std::string target = std::to_string(stopped_at + 5000);
  ASSERT_EQ(test::run_gouge({"run", scene, "-o", out, "--resume", ckpt, "--set", "run.steps=" + target}, log,
                            dir.file("log2")),
            0)
      << log;
  h5::Id f = h5::open_file(out, false);
  EXPECT_EQ(h5::read_attr_string(f, "status"), "finished");
  auto steps = h5::read_array<double>(h5::open_group(f, "series"), "step");
  // Strictly increasing: the resumed rows follow the kept ones without overlap.
  for (std::size_t k = 1; k < steps.size(); ++k) ASSERT_LT(steps[k - 1], steps[k]) << k;
  EXPECT_EQ(steps.back(), static_cast<double>(stopped_at + 5000));
  // The CSV follows the HDF5 file row for row.
  std::string csv = test::read_text(dir.file("long.csv"));
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), steps.size() + 1);
}

// SIGKILL cannot be handled: the file must still be readable, with every
// sample up to the last flush.
TEST(Runner, SigkillLeavesAReadableFileUpToTheLastFlush) {
  test::TempDir dir;
  std::string scene = dir.write("long.yaml", kLongScene);
  std::string out = dir.file("killed.h5");
  test::Child c({"run", scene, "-o", out}, dir.file("log"));
  ASSERT_TRUE(test::wait_for([&] { return std::filesystem::exists(out); }, 20));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  c.signal(SIGKILL);
  EXPECT_EQ(c.wait(), 128 + SIGKILL);
  std::int64_t rows = rows_in(out);
  EXPECT_GT(rows, 1);
  h5::Id f = h5::open_file(out, false);
  h5::Id g = h5::open_group(f, "series");
  for (const auto& name : h5::list(g)) EXPECT_EQ(h5::length(g, name), rows) << name;
  EXPECT_EQ(h5::read_attr_int(f, "samples"), rows);
}

// Independent readers: h5dump and h5py (Debian's python3-h5py).
TEST(Runner, OutputIsReadableByH5dumpAndH5py) {
  test::TempDir dir;
  std::string scene = dir.write("s.yaml", kLongScene);
  std::string out = dir.file("o.h5");
  std::string log;
  ASSERT_EQ(test::run_gouge({"run", scene, "-o", out, "--set", "run.steps=5000", "--quiet"}, log, dir.file("l")), 0) << log;
  std::string dump = shell("h5dump -d /series/step " + out);
  EXPECT_NE(dump.find("DATASET \"/series/step\""), std::string::npos) << dump;
  EXPECT_NE(dump.find("(0): 0, 1000, 2000, 3000, 4000, 5000"), std::string::npos) << dump;
  std::string py = shell("/usr/bin/python3 -c \"import h5py; f = h5py.File('" + out +
                         "', 'r'); print(len(f['series/kinetic_energy']), f.attrs['status'], "
                         "f['parameters/scene/time'].attrs['dt'])\"");
  EXPECT_NE(py.find("6 finished 1e-06"), std::string::npos) << py;
}

}  // namespace

// --json-progress: one JSON object per progress line on stderr, the last one
// final at fraction 1, even with --quiet (scripts read it).
TEST(Runner, JsonProgressLinesEndWithTheFinalOne) {
  test::TempDir dir;
  const std::string scene = dir.write("f.yaml", R"(plugins: [integrator, body_force]
time: {dt: 1 ms}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [[0, 0, 0.01]]}
engines:
  - type: force_resetter
  - {type: body_force, acceleration: [0 m/s^2, -9.81 m/s^2]}
  - type: newton
run: {steps: 500}
)");
  std::string out;
  ASSERT_EQ(test::run_gouge({"run", scene, "-o", dir.file("o.h5"), "--quiet", "--json-progress"}, out, dir.file("log")), 0)
      << out;
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);)
    if (l.rfind("{\"progress\": ", 0) == 0) lines.push_back(l);
  ASSERT_GE(lines.size(), 2u) << out;
  EXPECT_NE(lines.back().find("\"step\": 500,"), std::string::npos) << lines.back();
  EXPECT_NE(lines.back().find("\"final\": true"), std::string::npos) << lines.back();
  EXPECT_NE(lines.back().find("\"progress\": 1,"), std::string::npos) << lines.back();
}
