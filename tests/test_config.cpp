// Scene files as located trees: every value remembers file, line and column
// through includes and --set overrides, so an error points at what to fix.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gouge/config.hpp"
#include "gouge/error.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;
using gouge::test::TempDir;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The InputError thrown by f; fails the test if f does not throw one.
template <class F>
InputError input_error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError(SourceLoc{}, "", "(none thrown)");
}

std::string canon(const std::string& p) { return std::filesystem::weakly_canonical(p).string(); }

// ---------------------------------------------------------------------------
// parse_yaml

TEST(ParseYaml, KeepsFileLineAndColumnOfEveryNode) {
  const std::string text =
      "dt: 1 us\n"                // line 1
      "box:\n"                    // line 2
      "  size: [4 mm, 2 mm]\n"    // line 3
      "engines:\n"                // line 4
      "  - type: newton\n"        // line 5
      "    label: n1\n";          // line 6
  ConfigNode root = parse_yaml(text, "scene.yaml");
  ASSERT_TRUE(root.is_map());
  ASSERT_EQ(root.entries().size(), 3u);
  // Insertion order is kept (the resolved scene is written back in this order).
  EXPECT_EQ(root.entries()[0].key, "dt");
  EXPECT_EQ(root.entries()[1].key, "box");
  EXPECT_EQ(root.entries()[2].key, "engines");

  const ConfigNode::Entry* dt = root.find_entry("dt");
  ASSERT_NE(dt, nullptr);
  EXPECT_EQ(dt->value.text(), "1 us");
  EXPECT_EQ(dt->key_loc.file, "scene.yaml");
  EXPECT_EQ(dt->key_loc.line, 1);
  EXPECT_EQ(dt->key_loc.column, 1);
  EXPECT_EQ(dt->value.loc().line, 1);
  EXPECT_EQ(dt->value.loc().column, 5);

  const ConfigNode* size = root.find("box")->find("size");
  ASSERT_NE(size, nullptr);
  ASSERT_TRUE(size->is_sequence());
  ASSERT_EQ(size->items().size(), 2u);
  EXPECT_EQ(size->loc().line, 3);
  EXPECT_EQ(size->loc().column, 9);
  EXPECT_EQ(size->items()[0].text(), "4 mm");
  EXPECT_EQ(size->items()[0].loc().column, 10);
  EXPECT_EQ(size->items()[1].text(), "2 mm");
  EXPECT_EQ(size->items()[1].loc().line, 3);
  EXPECT_EQ(size->items()[1].loc().column, 16);

  const ConfigNode& engine = root.find("engines")->items().at(0);
  ASSERT_TRUE(engine.is_map());
  EXPECT_EQ(engine.loc().line, 5);
  EXPECT_EQ(engine.loc().column, 5);
  EXPECT_EQ(engine.find_entry("label")->key_loc.line, 6);
  EXPECT_EQ(engine.find("label")->text(), "n1");
  EXPECT_EQ(engine.find("label")->loc().str(), "scene.yaml:6:12");
}

TEST(ParseYaml, NullsAndEmptyDocuments) {
  ConfigNode root = parse_yaml("a: ~\nb: null\nc:\n", "s.yaml");
  EXPECT_TRUE(root.find("a")->is_null());
  EXPECT_TRUE(root.find("b")->is_null());
  EXPECT_TRUE(root.find("c")->is_null());
  EXPECT_EQ(root.find("missing"), nullptr);
  EXPECT_TRUE(parse_yaml("", "s.yaml").is_null());
  EXPECT_TRUE(parse_yaml("# only a comment\n", "s.yaml").is_null());
  // Quoted text stays text: "~" in quotes is not null.
  EXPECT_TRUE(parse_yaml("a: '~'\n", "s.yaml").find("a")->is_scalar());
}

TEST(ParseYaml, KindNames) {
  // Used in "expected a list, got a single value" messages.
  ConfigNode root = parse_yaml("s: 1\nl: [1]\nm: {a: 1}\nn: ~\n", "s.yaml");
  EXPECT_STREQ(root.find("s")->kind_name(), "a single value");
  EXPECT_STREQ(root.find("l")->kind_name(), "a list");
  EXPECT_STREQ(root.find("m")->kind_name(), "a mapping");
  EXPECT_STREQ(root.find("n")->kind_name(), "nothing");
}

TEST(ParseYaml, DuplicateKeyIsRefusedWithLineOfTheFirst) {
  // yaml-cpp keeps both; silently taking one would hide an edit the user made.
  InputError e = input_error_of([] {
    parse_yaml(
        "dt: 1 us\n"      // line 1
        "steps: 100\n"    // line 2
        "dt: 2 us\n",     // line 3
        "scene.yaml");
  });
  EXPECT_EQ(e.key(), "dt");
  EXPECT_EQ(e.loc().file, "scene.yaml");
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_EQ(e.loc().column, 1);
  EXPECT_TRUE(contains(e.message(), "appears twice")) << e.what();
  EXPECT_TRUE(contains(e.message(), "first at line 1")) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind("scene.yaml:3:1: 'dt': ", 0), 0u) << e.what();
}

TEST(ParseYaml, DuplicateKeyInANestedMapping) {
  InputError e = input_error_of([] {
    parse_yaml(
        "box:\n"            // line 1
        "  width: 4 mm\n"   // line 2
        "  height: 2 mm\n"  // line 3
        "  width: 5 mm\n",  // line 4
        "scene.yaml");
  });
  EXPECT_EQ(e.key(), "width");
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.loc().column, 3);
  EXPECT_TRUE(contains(e.message(), "first at line 2")) << e.what();
}

TEST(ParseYaml, SameKeyInDifferentMappingsIsFine) {
  EXPECT_NO_THROW(parse_yaml("a:\n  x: 1\nb:\n  x: 2\n", "s.yaml"));
}

TEST(ParseYaml, SyntaxErrorCarriesLineAndColumn) {
  InputError e = input_error_of([] {
    parse_yaml(
        "dt: 1 us\n"       // line 1
        "box:\n"           // line 2
        "  width: 4 mm\n"  // line 3
        " height: 2 mm\n", // line 4: bad indentation
        "scene.yaml");
  });
  EXPECT_EQ(e.loc().file, "scene.yaml");
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_GT(e.loc().column, 0);
  EXPECT_TRUE(contains(e.message(), "YAML syntax error")) << e.what();
  EXPECT_EQ(std::string(e.what()).rfind("scene.yaml:4:", 0), 0u) << e.what();

  // An unclosed flow list is reported where the parser gave up (line 2).
  e = input_error_of([] { parse_yaml("size: [1 mm, 2 mm\nsteps: 3\n", "s.yaml"); });
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_TRUE(contains(e.message(), "YAML syntax error")) << e.what();
}

TEST(ParseYaml, ComplexKeyIsRefused) {
  InputError e = input_error_of([] { parse_yaml("? [a, b]\n: 1\n", "s.yaml"); });
  EXPECT_TRUE(contains(e.message(), "plain name")) << e.what();
  EXPECT_EQ(e.loc().line, 1);
}

TEST(ParseYaml, ToYamlRoundTrips) {
  // The resolved scene is stored in outputs as YAML; reading it back must
  // give the same tree.
  ConfigNode a = parse_yaml("dt: 1 us\nbox: {w: 4 mm, h: 2 mm}\nlist: [1, two, ~]\n", "s.yaml");
  ConfigNode b = parse_yaml(a.to_yaml(), "again");
  ASSERT_TRUE(b.is_map());
  EXPECT_EQ(b.find("dt")->text(), "1 us");
  EXPECT_EQ(b.find("box")->entries()[0].key, "w");
  EXPECT_EQ(b.find("box")->find("h")->text(), "2 mm");
  ASSERT_EQ(b.find("list")->items().size(), 3u);
  EXPECT_EQ(b.find("list")->items()[1].text(), "two");
  EXPECT_TRUE(b.find("list")->items()[2].is_null());
}

// ---------------------------------------------------------------------------
// ConfigNode editing and merge_into

TEST(ConfigNode, SetReplacesInPlaceAndEraseRemoves) {
  ConfigNode m = parse_yaml("a: 1\nb: 2\nc: 3\n", "s.yaml");
  m.set("b", SourceLoc{"other", 9, 9}, ConfigNode::scalar("20", SourceLoc{"other", 9, 12}));
  ASSERT_EQ(m.entries().size(), 3u);
  EXPECT_EQ(m.entries()[1].key, "b");  // position kept
  EXPECT_EQ(m.find("b")->text(), "20");
  EXPECT_EQ(m.find_entry("b")->key_loc.line, 9);
  m.set("d", SourceLoc{}, ConfigNode::scalar("4", SourceLoc{}));
  EXPECT_EQ(m.entries().back().key, "d");
  EXPECT_TRUE(m.erase("a"));
  EXPECT_FALSE(m.erase("a"));
  EXPECT_EQ(m.find("a"), nullptr);
  EXPECT_EQ(m.entries().size(), 3u);

  // set() on a non-map turns it into a map.
  ConfigNode s = ConfigNode::scalar("x", SourceLoc{});
  s.set("k", SourceLoc{}, ConfigNode::scalar("v", SourceLoc{}));
  EXPECT_TRUE(s.is_map());
  EXPECT_EQ(s.find("k")->text(), "v");
}

TEST(MergeInto, MapsMergeKeyByKeyAndEverythingElseReplaces) {
  ConfigNode base = parse_yaml(
      "box: {w: 4 mm, h: 2 mm}\n"
      "list: [1, 2, 3]\n"
      "dt: 1 us\n"
      "sec: {a: 1}\n",
      "base.yaml");
  ConfigNode over = parse_yaml(
      "box: {h: 3 mm, d: 1 mm}\n"
      "list: [9]\n"
      "dt: 2 us\n"
      "sec: plain\n"
      "new: yes\n",
      "over.yaml");
  merge_into(base, over);
  const ConfigNode* box = base.find("box");
  ASSERT_EQ(box->entries().size(), 3u);
  EXPECT_EQ(box->find("w")->text(), "4 mm");
  EXPECT_EQ(box->find("w")->loc().file, "base.yaml");
  EXPECT_EQ(box->find("h")->text(), "3 mm");
  EXPECT_EQ(box->find("h")->loc().file, "over.yaml");
  EXPECT_EQ(box->find("d")->text(), "1 mm");
  // Lists are replaced whole, not concatenated or merged by index.
  ASSERT_EQ(base.find("list")->items().size(), 1u);
  EXPECT_EQ(base.find("list")->items()[0].text(), "9");
  EXPECT_EQ(base.find("dt")->text(), "2 us");
  EXPECT_TRUE(base.find("sec")->is_scalar());
  EXPECT_EQ(base.find("new")->text(), "yes");
}

// ---------------------------------------------------------------------------
// load_scene_file and include:

TEST(LoadScene, IncludedBaseIsOverriddenByTheIncludingFile) {
  TempDir dir;
  std::string base = dir.write("base.yaml",
                               "dt: 1 us\n"          // line 1
                               "box:\n"              // line 2
                               "  width: 4 mm\n"     // line 3
                               "  height: 2 mm\n"    // line 4
                               "engines:\n"          // line 5
                               "  - type: a\n"       // line 6
                               "  - type: b\n");     // line 7
  std::string scene = dir.write("scene.yaml",
                                "include: base.yaml\n"  // line 1
                                "box:\n"                // line 2
                                "  height: 3 mm\n"      // line 3
                                "engines:\n"            // line 4
                                "  - type: c\n"         // line 5
                                "steps: 10\n");         // line 6
  SceneSource src = load_scene_file(scene);
  EXPECT_EQ(src.path, scene);
  const ConfigNode& r = src.root;
  ASSERT_TRUE(r.is_map());
  // `include` itself is consumed, not left for the scene parser to reject.
  EXPECT_EQ(r.find("include"), nullptr);

  // From the base, still located in the base.
  EXPECT_EQ(r.find("dt")->text(), "1 us");
  EXPECT_EQ(r.find("dt")->loc().file, base);
  EXPECT_EQ(r.find("dt")->loc().line, 1);
  // Maps merge key by key.
  EXPECT_EQ(r.find("box")->find("width")->text(), "4 mm");
  EXPECT_EQ(r.find("box")->find("width")->loc().line, 3);
  EXPECT_EQ(r.find("box")->find("height")->text(), "3 mm");
  EXPECT_EQ(r.find("box")->find("height")->loc().file, scene);
  EXPECT_EQ(r.find("box")->find("height")->loc().line, 3);
  // Lists replace: the base's two engines are gone.
  ASSERT_EQ(r.find("engines")->items().size(), 1u);
  EXPECT_EQ(r.find("engines")->items()[0].find("type")->text(), "c");
  EXPECT_EQ(r.find("engines")->items()[0].loc().line, 5);
  EXPECT_EQ(r.find("steps")->text(), "10");

  // Both texts are kept for the output file's provenance.
  ASSERT_EQ(src.files.size(), 2u);
  EXPECT_EQ(src.files[0].first, scene);
  EXPECT_EQ(src.files[1].first, (std::filesystem::path(dir.path()) / "base.yaml").string());
  EXPECT_TRUE(contains(src.files[1].second, "height: 2 mm"));
}

TEST(LoadScene, IncludeListLaterFilesOverrideEarlier) {
  TempDir dir;
  dir.write("one.yaml", "a: 1\nb: 1\nc: 1\n");
  dir.write("two.yaml", "b: 2\nc: 2\n");
  std::string scene = dir.write("scene.yaml", "include: [one.yaml, two.yaml]\nc: 3\n");
  ConfigNode r = load_scene_file(scene).root;
  EXPECT_EQ(r.find("a")->text(), "1");
  EXPECT_EQ(r.find("b")->text(), "2");
  EXPECT_EQ(r.find("c")->text(), "3");
}

TEST(LoadScene, NestedIncludesAreRelativeToTheIncludingFile) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("sub"));
  // A decoy next to the top file: resolving relative to the top file, or to
  // the working directory, would pick this up instead.
  dir.write("deep.yaml", "depth: decoy\n");
  std::string deep = dir.write("sub/deep.yaml", "depth: deep\nfrom_deep: 1\nwho: deep\n");
  dir.write("sub/mid.yaml", "include: deep.yaml\nwho: mid\nfrom_mid: 1\n");
  std::string scene = dir.write("scene.yaml", "include: sub/mid.yaml\nwho: top\n");
  SceneSource src = load_scene_file(scene);
  const ConfigNode& r = src.root;
  EXPECT_EQ(r.find("depth")->text(), "deep");
  EXPECT_EQ(canon(r.find("depth")->loc().file), canon(deep));
  EXPECT_EQ(r.find("from_deep")->text(), "1");
  EXPECT_EQ(r.find("from_mid")->text(), "1");
  EXPECT_EQ(r.find("who")->text(), "top");
  EXPECT_EQ(src.files.size(), 3u);
}

TEST(LoadScene, AbsoluteIncludePath) {
  TempDir dir;
  std::string base = dir.write("base.yaml", "a: 1\n");
  TempDir other;
  std::string scene = other.write("scene.yaml", "include: " + base + "\nb: 2\n");
  ConfigNode r = load_scene_file(scene).root;
  EXPECT_EQ(r.find("a")->text(), "1");
  EXPECT_EQ(r.find("b")->text(), "2");
}

TEST(LoadScene, IncludeCycleIsRefused) {
  TempDir dir;
  std::string a = dir.write("a.yaml", "include: b.yaml\nx: 1\n");
  std::string b = dir.write("b.yaml",
                            "y: 2\n"              // line 1
                            "include: a.yaml\n"); // line 2: closes the cycle
  InputError e = input_error_of([&] { load_scene_file(a); });
  EXPECT_EQ(e.key(), "include");
  EXPECT_TRUE(contains(e.message(), "include cycle")) << e.what();
  EXPECT_TRUE(contains(e.message(), "a.yaml")) << e.what();
  // Located at the include that closes the cycle.
  EXPECT_EQ(canon(e.loc().file), canon(b));
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 10);
}

TEST(LoadScene, SelfIncludeIsACycle) {
  TempDir dir;
  std::string a = dir.write("a.yaml", "include: ./a.yaml\n");
  InputError e = input_error_of([&] { load_scene_file(a); });
  EXPECT_TRUE(contains(e.message(), "include cycle")) << e.what();
  EXPECT_EQ(e.loc().line, 1);
}

TEST(LoadScene, DiamondIncludeIsNotACycle) {
  // top includes left and right, both include common: legitimate reuse.
  TempDir dir;
  dir.write("common.yaml", "c: 1\n");
  dir.write("left.yaml", "include: common.yaml\nl: 1\n");
  dir.write("right.yaml", "include: common.yaml\nr: 1\n");
  std::string top = dir.write("top.yaml", "include: [left.yaml, right.yaml]\n");
  ConfigNode r;
  ASSERT_NO_THROW(r = load_scene_file(top).root);
  EXPECT_EQ(r.find("c")->text(), "1");
  EXPECT_EQ(r.find("l")->text(), "1");
  EXPECT_EQ(r.find("r")->text(), "1");
}

TEST(LoadScene, MissingIncludeIsLocatedAtTheInclude) {
  TempDir dir;
  std::string scene = dir.write("scene.yaml",
                                "dt: 1 us\n"                 // line 1
                                "include:\n"                 // line 2
                                "  - there.yaml\n"           // line 3
                                "  - not-there.yaml\n");     // line 4
  dir.write("there.yaml", "a: 1\n");
  InputError e = input_error_of([&] { load_scene_file(scene); });
  EXPECT_TRUE(contains(e.message(), "cannot open scene file")) << e.what();
  EXPECT_TRUE(contains(e.message(), "not-there.yaml")) << e.what();
  EXPECT_EQ(e.loc().file, scene);
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.loc().column, 5);
}

TEST(LoadScene, MissingTopFileNamesIt) {
  InputError e = input_error_of([] { load_scene_file("/nonexistent/gouge/scene.yaml"); });
  EXPECT_TRUE(contains(e.message(), "cannot open scene file '/nonexistent/gouge/scene.yaml'")) << e.what();
  EXPECT_EQ(e.loc().line, 0);
}

TEST(LoadScene, ErrorsInsideAnIncludedFileNameThatFile) {
  TempDir dir;
  std::string base = dir.write("base.yaml",
                               "a: 1\n"   // line 1
                               "b: 2\n"   // line 2
                               "a: 3\n"); // line 3
  std::string scene = dir.write("scene.yaml", "include: base.yaml\n");
  InputError e = input_error_of([&] { load_scene_file(scene); });
  EXPECT_EQ(canon(e.loc().file), canon(base));
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_EQ(e.key(), "a");
  EXPECT_TRUE(contains(e.message(), "first at line 1")) << e.what();

  dir.write("base.yaml", "a: 1\n  b: 2\n");
  e = input_error_of([&] { load_scene_file(scene); });
  EXPECT_EQ(canon(e.loc().file), canon(base));
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_TRUE(contains(e.message(), "YAML syntax error")) << e.what();
}

TEST(LoadScene, SceneMustBeAMapping) {
  TempDir dir;
  std::string scene = dir.write("scene.yaml", "- a\n- b\n");
  InputError e = input_error_of([&] { load_scene_file(scene); });
  EXPECT_TRUE(contains(e.message(), "must be a mapping")) << e.what();
  EXPECT_EQ(e.loc().line, 1);
}

// An empty scene is refused as such (a wrong or truncated file); an empty
// included file adds nothing.
TEST(LoadScene, EmptySceneIsRefusedAnEmptyIncludeAddsNothing) {
  TempDir dir;
  std::string scene = dir.write("scene.yaml", "# nothing yet\n");
  InputError e = input_error_of([&] { load_scene_file(scene); });
  EXPECT_TRUE(contains(e.message(), "the scene file is empty")) << e.what();
  EXPECT_EQ(e.loc().line, 1);

  dir.write("empty.yaml", "# nothing yet\n");
  scene = dir.write("scene.yaml", "include: empty.yaml\ntitle: t\n");
  ConfigNode r = load_scene_file(scene).root;
  ASSERT_TRUE(r.is_map());
  ASSERT_EQ(r.entries().size(), 1u);
  EXPECT_EQ(r.entries()[0].key, "title");
}

TEST(LoadScene, IncludeMustBeFileNames) {
  TempDir dir;
  std::string scene = dir.write("scene.yaml", "include: {file: base.yaml}\n");
  InputError e = input_error_of([&] { load_scene_file(scene); });
  EXPECT_EQ(e.key(), "include");
  EXPECT_TRUE(contains(e.message(), "expected a file name or a list of file names")) << e.what();

  scene = dir.write("scene.yaml",
                    "include:\n"          // line 1
                    "  - [base.yaml]\n"); // line 2
  e = input_error_of([&] { load_scene_file(scene); });
  EXPECT_EQ(e.key(), "include");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_TRUE(contains(e.message(), "expected a file name")) << e.what();
}

// ---------------------------------------------------------------------------
// apply_override (--set a.b=value)

const char* kEngines =
    "dt: 1 us\n"
    "box: {width: 4 mm}\n"
    "physics:\n"
    "engines:\n"
    "  - type: newton\n"
    "    label: fast\n"
    "    damping: 0.1\n"
    "  - type: newton\n"
    "    label: slow\n"
    "    damping: 0.2\n"
    "  - type: gravity\n"
    "    g: -9.81 m/s^2\n"
    "  - type: contact\n"
    "  - type: contact\n";

TEST(ApplyOverride, SetsAnExistingNestedScalar) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  apply_override(r, "box.width=5 mm");
  EXPECT_EQ(r.find("box")->find("width")->text(), "5 mm");
  apply_override(r, "dt=2 us");
  EXPECT_EQ(r.find("dt")->text(), "2 us");
  // The value is attributed to the command line, not the scene file.
  EXPECT_TRUE(contains(r.find("dt")->loc().file, "command line --set dt=2 us")) << r.find("dt")->loc().file;
  EXPECT_TRUE(contains(r.find_entry("dt")->key_loc.file, "command line")) << r.find_entry("dt")->key_loc.file;
}

TEST(ApplyOverride, ValueHasNoFileLineOrColumn) {
  // A --set value is not in any file: line 0, so nothing resolves a path
  // against the text "command line --set ..." or prints a bogus ":1:1".
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  apply_override(r, "box.size=[1 mm, {a: 2 mm}]");
  const ConfigNode* size = r.find("box")->find("size");
  ASSERT_TRUE(size->is_sequence());
  EXPECT_EQ(size->loc().line, 0);
  EXPECT_EQ(size->items()[0].loc().line, 0);
  EXPECT_EQ(size->items()[0].loc().file, "command line --set box.size=[1 mm, {a: 2 mm}]");
  EXPECT_EQ(size->items()[1].find_entry("a")->key_loc.line, 0);
  EXPECT_EQ(size->items()[1].find("a")->loc().line, 0);
  EXPECT_EQ(size->items()[1].find("a")->text(), "2 mm");
  EXPECT_EQ(size->items()[0].loc().str(), "command line --set box.size=[1 mm, {a: 2 mm}]");
  // Untouched values keep their scene-file locations.
  EXPECT_EQ(r.find("box")->find("width")->loc().line, 2);
}

TEST(ApplyOverride, CreatesMissingKeysAndFillsNulls) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  apply_override(r, "output.every.state=100");
  ASSERT_NE(r.find("output"), nullptr);
  EXPECT_EQ(r.find("output")->find("every")->find("state")->text(), "100");
  // `physics:` was written empty (null): setting inside it makes it a map.
  apply_override(r, "physics.gravity=-9.81 m/s^2");
  ASSERT_TRUE(r.find("physics")->is_map());
  EXPECT_EQ(r.find("physics")->find("gravity")->text(), "-9.81 m/s^2");
  // Merging keeps the siblings.
  apply_override(r, "box.height=2 mm");
  EXPECT_EQ(r.find("box")->find("width")->text(), "4 mm");
  EXPECT_EQ(r.find("box")->find("height")->text(), "2 mm");
}

TEST(ApplyOverride, ValueIsParsedAsYaml) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  apply_override(r, "box.size=[1 mm, 2 mm]");
  const ConfigNode* size = r.find("box")->find("size");
  ASSERT_TRUE(size->is_sequence());
  ASSERT_EQ(size->items().size(), 2u);
  EXPECT_EQ(size->items()[0].text(), "1 mm");
  EXPECT_EQ(size->items()[1].text(), "2 mm");

  apply_override(r, "box={w: 1 mm, h: 2 mm}");
  ASSERT_TRUE(r.find("box")->is_map());
  EXPECT_EQ(r.find("box")->find("width"), nullptr);  // replaced, not merged
  EXPECT_EQ(r.find("box")->find("h")->text(), "2 mm");

  // Only the first '=' separates path from value.
  apply_override(r, "note=a=b");
  EXPECT_EQ(r.find("note")->text(), "a=b");
  // An empty value is an empty string, not a deletion.
  apply_override(r, "note=");
  ASSERT_TRUE(r.find("note")->is_scalar());
  EXPECT_EQ(r.find("note")->text(), "");
}

TEST(ApplyOverride, BadYamlValueIsAnInputError) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  InputError e = input_error_of([&] { apply_override(r, "box.size=[1 mm, 2 mm"); });
  EXPECT_TRUE(contains(e.message(), "YAML syntax error")) << e.what();
  EXPECT_TRUE(contains(e.loc().file, "--set box.size=[1 mm, 2 mm")) << e.what();
}

TEST(ApplyOverride, SelectsListItemsByLabel) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  apply_override(r, "engines.slow.damping=0.5");
  const auto& items = r.find("engines")->items();
  EXPECT_EQ(items[0].find("damping")->text(), "0.1");
  EXPECT_EQ(items[1].find("damping")->text(), "0.5");
}

TEST(ApplyOverride, SelectsUnlabelledListItemsByType) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  apply_override(r, "engines.gravity.g=-1 m/s^2");
  EXPECT_EQ(r.find("engines")->items()[2].find("g")->text(), "-1 m/s^2");
}

TEST(ApplyOverride, LabelledItemsAreNotSelectedByType) {
  // Both newtons have labels: "newton" must not silently pick one.
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  InputError e = input_error_of([&] { apply_override(r, "engines.newton.damping=0"); });
  EXPECT_EQ(e.key(), "engines.newton");
  EXPECT_TRUE(contains(e.message(), "no list item has label or type 'newton'")) << e.what();
}

TEST(ApplyOverride, AmbiguousTypeIsRefused) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  InputError e = input_error_of([&] { apply_override(r, "engines.contact.k=1 N/m"); });
  EXPECT_EQ(e.key(), "engines.contact");
  EXPECT_TRUE(contains(e.message(), "more than one item matches 'contact'")) << e.what();
  EXPECT_TRUE(contains(e.message(), "labels")) << e.what();
}

TEST(ApplyOverride, SelectsListItemsByIndex) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  apply_override(r, "engines.3.k=1 N/m");
  apply_override(r, "engines.4.k=2 N/m");
  const auto& items = r.find("engines")->items();
  EXPECT_EQ(items[3].find("k")->text(), "1 N/m");
  EXPECT_EQ(items[4].find("k")->text(), "2 N/m");
  EXPECT_EQ(items[3].find("type")->text(), "contact");  // merged into, not replaced

  InputError e = input_error_of([&] { apply_override(r, "engines.5.k=1 N/m"); });
  EXPECT_EQ(e.key(), "engines.5");
  EXPECT_TRUE(contains(e.message(), "no list item")) << e.what();
  EXPECT_THROW(apply_override(r, "engines.-1.k=1"), InputError);
}

TEST(ApplyOverride, LastSegmentInAListReplacesTheItem) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  apply_override(r, "engines.fast={type: verlet}");
  const auto& items = r.find("engines")->items();
  ASSERT_EQ(items.size(), 5u);
  EXPECT_EQ(items[0].find("type")->text(), "verlet");
  EXPECT_EQ(items[0].find("label"), nullptr);
}

TEST(ApplyOverride, MalformedAssignments) {
  ConfigNode r = parse_yaml(kEngines, "scene.yaml");
  for (const char* bad : {"box.width", "=5 mm"}) {
    InputError e = input_error_of([&] { apply_override(r, bad); });
    EXPECT_TRUE(contains(e.message(), "expected --set key.path=value")) << bad << ": " << e.what();
    EXPECT_TRUE(contains(e.loc().file, "command line --set")) << e.what();
  }
  for (const char* bad : {"box..width=5 mm", ".box=1", "box.=1"}) {
    InputError e = input_error_of([&] { apply_override(r, bad); });
    EXPECT_TRUE(contains(e.message(), "empty segment")) << bad << ": " << e.what();
  }
  // A scalar has no keys to set.
  InputError e = input_error_of([&] { apply_override(r, "dt.unit=s"); });
  EXPECT_EQ(e.key(), "dt.unit");
  EXPECT_TRUE(contains(e.message(), "cannot set a key inside a single value")) << e.what();
  // Nothing was changed by the failed attempts ("box.=1" once replaced box).
  EXPECT_EQ(r.find("dt")->text(), "1 us");
  ASSERT_TRUE(r.find("box")->is_map());
  ASSERT_NE(r.find("box")->find("width"), nullptr);
  EXPECT_EQ(r.find("box")->find("width")->text(), "4 mm");
}

// ---------------------------------------------------------------------------
// edit_distance and nearest ("did you mean")

TEST(EditDistance, Levenshtein) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("flaw", "lawn"), 2u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("damping", "damping"), 0u);
  EXPECT_EQ(edit_distance("damping", "dampign"), 2u);  // a swap is two edits
  EXPECT_EQ(edit_distance("radius", "radus"), 1u);
  EXPECT_EQ(edit_distance("abc", "xyz"), 3u);
  EXPECT_EQ(edit_distance("gravity", "gravty"), edit_distance("gravty", "gravity"));
}

TEST(Nearest, SuggestsAPlausibleMisspelling) {
  std::vector<std::string> keys = {"damping", "gravity", "restitution", "radius"};
  EXPECT_EQ(nearest("dampng", keys), "damping");
  EXPECT_EQ(nearest("radus", keys), "radius");
  EXPECT_EQ(nearest("gravity", keys), "gravity");
  // 11 letters: up to 3 edits is still a misspelling...
  EXPECT_EQ(nearest("restitusiom", keys), "restitution");  // 2 edits
  EXPECT_EQ(nearest("rstitusiom", keys), "restitution");   // 3 edits
  // ...but a different word is not.
  EXPECT_EQ(nearest("temperature", keys), "");
  EXPECT_EQ(nearest("xyzzy", keys), "");
  EXPECT_EQ(nearest("anything", {}), "");
}

TEST(Nearest, ShortWordsAllowTwoEdits) {
  // The limit is max(2, length/3): "dt" vs "dx" is one edit.
  EXPECT_EQ(nearest("dx", {"dt", "steps"}), "dt");
  EXPECT_EQ(nearest("abcdef", {"abcxyz"}), "");  // 3 edits in 6 letters
  EXPECT_EQ(nearest("abcdef", {"abcdyz"}), "abcdyz");  // 2 edits
}

TEST(Nearest, FirstOfEquallyNearCandidatesWins) {
  EXPECT_EQ(nearest("cat", {"bat", "hat"}), "bat");
  EXPECT_EQ(nearest("cat", {"hat", "bat"}), "hat");
}

}  // namespace
