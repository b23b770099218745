// Plugins are real shared libraries loaded with dlopen; the loader refuses a
// wrong ABI, a library without the entry point and a foreign compiler ABI.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gouge/error.hpp"
#include "gouge/plugin_loader.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

std::string bad(const std::string& name) { return std::string(GOUGE_TEST_BAD_PLUGIN_DIR) + "/gouge_" + name + ".so"; }

bool mapped_into_process(const std::string& path) {
  std::ifstream maps("/proc/self/maps");
  std::string canon = std::filesystem::canonical(path).string();
  for (std::string line; std::getline(maps, line);)
    if (line.find(canon) != std::string::npos) return true;
  return false;
}

std::string load_error(const std::string& path) {
  PluginManager pm;
  try {
    pm.load(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Plugins, LoadsByNameFromTheBuildTreeWithDlopen) {
  PluginManager pm;
  std::string path = pm.locate("integrator");
  ASSERT_FALSE(path.empty());
  EXPECT_FALSE(mapped_into_process(path)) << "the test binary must not link plugins";
  const LoadedPlugin& lp = pm.load("integrator");
  EXPECT_EQ(lp.name, "integrator");
  EXPECT_EQ(lp.abi_version, kPluginAbiVersion);
  EXPECT_TRUE(mapped_into_process(path));
  const ComponentSpec* newton = pm.find(ComponentKind::Engine, "newton");
  ASSERT_NE(newton, nullptr);
  EXPECT_EQ(newton->plugin, "integrator");
  EXPECT_EQ(pm.find(ComponentKind::Measurement, "newton"), nullptr);
  // Loading twice is idempotent.
  EXPECT_EQ(&pm.load("integrator"), &lp);
}

TEST(Plugins, RefusesAWrongAbiVersion) {
  std::string e = load_error(bad("bad_abi"));
  EXPECT_NE(e.find("ABI 999"), std::string::npos) << e;
  EXPECT_NE(e.find("refusing"), std::string::npos) << e;
}

TEST(Plugins, RefusesALibraryWithoutTheEntryPoint) {
  std::string e = load_error(bad("no_entry"));
  EXPECT_NE(e.find("not a gouge plugin"), std::string::npos) << e;
  EXPECT_NE(e.find("gouge_plugin_info"), std::string::npos) << e;
}

TEST(Plugins, RefusesAForeignCompilerAbi) {
  std::string e = load_error(bad("bad_build_id"));
  EXPECT_NE(e.find("incompatible compiler ABI"), std::string::npos) << e;
}

TEST(Plugins, APluginOfAnotherStdStringAbiGetsTheCompilerAbiMessage) {
  // dlopen alone fails with "undefined symbol" (the core's std::string
  // symbols are mangled differently); the loader reads the plugin's
  // description lazily and names the compiler ABI instead.
  std::string e = load_error(bad("old_string_abi"));
  EXPECT_NE(e.find("incompatible compiler ABI"), std::string::npos) << e;
  EXPECT_NE(e.find("cxx11-abi-0"), std::string::npos) << e;
}

TEST(Plugins, ARenamedLibraryIsRefusedWhenListed) {
  // `gouge plugins` (inspect) applies loading's check: gouge_<name>.so must
  // call itself <name>, or a scene listing <name> would refuse it.
  test::TempDir dir;
  std::filesystem::copy_file(bad("good_test"), dir.path() + "/gouge_renamed.so");
  try {
    PluginManager::inspect(dir.path() + "/gouge_renamed.so");
    FAIL() << "a renamed plugin was listed as fine";
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("calls itself 'good_test'"), std::string::npos) << m;
    EXPECT_NE(m.find("gouge_good_test.so"), std::string::npos) << m;
  }
}

TEST(Plugins, ASecondCopyOnTheSearchPathIsReportedAsShadowed) {
  test::TempDir a, b;
  std::filesystem::copy_file(bad("good_test"), a.path() + "/gouge_good_test.so");
  std::filesystem::copy_file(bad("good_test"), b.path() + "/gouge_good_test.so");
  ::setenv("GOUGE_PLUGIN_PATH", (a.path() + ":" + b.path() + ":" + a.path()).c_str(), 1);
  PluginManager pm;
  ::unsetenv("GOUGE_PLUGIN_PATH");
  const auto sh = pm.shadowed();
  ASSERT_EQ(sh.size(), 1u) << "the same directory twice is not a second copy";
  EXPECT_EQ(sh[0].first, b.path() + "/gouge_good_test.so");
  EXPECT_EQ(sh[0].second, a.path() + "/gouge_good_test.so");
  EXPECT_EQ(pm.locate("good_test"), a.path() + "/gouge_good_test.so");
}

TEST(Plugins, RefusesAFileThatIsNotALibrary) {
  test::TempDir dir;
  std::string p = dir.write("gouge_junk.so", "this is not an ELF file");
  std::string e = load_error(p);
  EXPECT_NE(e.find("cannot load plugin"), std::string::npos) << e;
}

TEST(Plugins, UnknownNameListsTheSearchPath) {
  PluginManager pm;
  try {
    pm.load("no_such_plugin");
    FAIL();
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("gouge_no_such_plugin.so"), std::string::npos) << m;
    EXPECT_NE(m.find(pm.search_path().front()), std::string::npos) << m;
    EXPECT_NE(m.find("GOUGE_PLUGIN_PATH"), std::string::npos) << m;
  }
}

TEST(Plugins, GougePluginPathIsSearchedFirst) {
  ::setenv("GOUGE_PLUGIN_PATH", GOUGE_TEST_BAD_PLUGIN_DIR, 1);
  PluginManager pm;
  ::unsetenv("GOUGE_PLUGIN_PATH");
  EXPECT_EQ(pm.search_path().front(), GOUGE_TEST_BAD_PLUGIN_DIR);
  const LoadedPlugin& lp = pm.load("good_test");
  EXPECT_EQ(lp.version, "1.2.3");
  EXPECT_NE(pm.find(ComponentKind::Engine, "call_counter"), nullptr);
}

TEST(Plugins, DiscoverFindsEveryInTreePluginAsASeparateLibrary) {
  PluginManager pm;
  std::vector<std::string> found = pm.discover();
  for (const char* name : {"integrator", "body_force", "basic_measurements", "csv_writer"}) {
    bool hit = false;
    for (const auto& f : found) hit = hit || f.find(std::string("gouge_") + name + ".so") != std::string::npos;
    EXPECT_TRUE(hit) << name;
  }
}

// A scene loads exactly the plugins it lists: an engine from another plugin
// is an error that says which plugin to add.
TEST(Plugins, SceneUsingAnUnlistedPluginSaysWhichToAdd) {
  test::TempDir dir;
  std::string scene = dir.write("s.yaml", R"(plugins: [integrator]
time: {dt: 1 ms}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [[0, 0, 0.01]]}
engines:
  - type: force_resetter
  - type: body_force
  - type: newton
run: {steps: 1}
)");
  PluginManager pm;
  try {
    Simulation sim(scene, {}, pm);
    FAIL();
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_EQ(e.loc().line, 7) << m;
    EXPECT_NE(m.find("provided by plugin 'body_force'"), std::string::npos) << m;
  }
  // Only the listed plugin was loaded.
  ASSERT_EQ(pm.loaded().size(), 1u);
  EXPECT_EQ(pm.loaded().front()->name, "integrator");
}

TEST(Plugins, MisspelledEngineTypeGetsASuggestion) {
  test::TempDir dir;
  std::string scene = dir.write("s.yaml", R"(plugins: [integrator]
time: {dt: 1 ms}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [[0, 0, 0.01]]}
engines:
  - type: force_resetter
  - type: newtn
run: {steps: 1}
)");
  PluginManager pm;
  try {
    Simulation sim(scene, {}, pm);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 7);
    EXPECT_NE(std::string(e.what()).find("did you mean 'newton'"), std::string::npos) << e.what();
  }
}

}  // namespace
