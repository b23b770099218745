// Parameter declarations drive scene validation: every mistake a scientist can
// make in a scene file (misspelled key, missing unit, wrong unit, out of
// bounds) must be refused with the file, line, column and key to fix.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gouge/component.hpp"
#include "gouge/config.hpp"
#include "gouge/error.hpp"
#include "gouge/params.hpp"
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

// The message of the gouge::Error thrown by f, or "" if none was thrown.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const std::string kCtx = "engine 'newton'";

ConfigNode yaml(const std::string& text, const std::string& origin = "scene.yaml") { return parse_yaml(text, origin); }

// Params keep pointers to their declarations, so declaration lists live in
// statics (as they do in components).
const ParamList& all_types() {
  static const ParamList p = {
      Param::real("radius", "mm", "particle radius").above(0),
      Param::integer("steps", "number of steps"),
      Param::boolean("dead", "skip this engine"),
      Param::string("name", "a name"),
      Param::enumeration("integrator", {"verlet", "euler", "leapfrog"}, "time scheme"),
      Param::vec2("size", "m", "box size"),
      Param::real_list("radii", "m", "radius classes"),
      Param::path("packing", "packing file"),
      Param::section("contact", {Param::real("stiffness", "N/m", "normal stiffness"),
                                 Param::real("friction", "1", "friction coefficient").def("0.5")},
                     "contact law"),
      Param::records("walls", {Param::string("name", "wall name"), Param::real("stiffness", "N/m", "k").def("1 N/m")},
                     "walls"),
      Param::raw("extra", "anything"),
  };
  return p;
}

const ParamList& engine() {
  static const ParamList p = {
      Param::real("radius", "mm", "particle radius").above(0),
      Param::real("damping", "1", "Cundall local damping coefficient").def("0").bounds(0, 1),
      Param::real("gravity", "m/s^2", "gravity along y").def("-9.81 m/s^2"),
      Param::integer("steps", "number of steps").def("10").at_least(1),
      Param::boolean("dead", "skip").def("false"),
      Param::string("name", "a name").def("run one"),
      Param::enumeration("integrator", {"verlet", "euler", "leapfrog"}, "time scheme").def("verlet"),
      Param::vec2("size", "mm", "box size").def("[4 mm, 2 mm]"),
      Param::real_list("radii", "m", "radius classes").def("[1 mm]"),
      Param::path("packing", "packing file").opt(),
      Param::raw("extra", "anything").opt(),
  };
  return p;
}

// ---------------------------------------------------------------------------
// Every type

TEST(ParseParams, EveryTypeIsParsed) {
  ConfigNode m = yaml(
      "radius: 9 mm\n"                  // 1
      "steps: 42\n"                     // 2
      "dead: yes\n"                     // 3
      "name: sand run\n"                // 4
      "integrator: euler\n"             // 5
      "size: [4 mm, 2 mm]\n"            // 6
      "radii: [1 mm, 2 mm, 3 um]\n"     // 7
      "packing: pack.h5\n"              // 8
      "contact:\n"                      // 9
      "  stiffness: 1e6 N/m\n"          // 10
      "walls:\n"                        // 11
      "  - name: top\n"                 // 12
      "  - name: bottom\n"              // 13
      "    stiffness: 2 kN/m\n"         // 14
      "extra: {any: [1, 2]}\n",         // 15
      "/data/runs/scene.yaml");
  Params p = parse_params(m, all_types(), kCtx);
  EXPECT_DOUBLE_EQ(p.real("radius"), 0.009);
  EXPECT_EQ(p.integer("steps"), 42);
  EXPECT_TRUE(p.boolean("dead"));
  EXPECT_EQ(p.str("name"), "sand run");
  EXPECT_EQ(p.str("integrator"), "euler");
  auto size = p.vec2("size");
  EXPECT_DOUBLE_EQ(size[0], 4e-3);
  EXPECT_DOUBLE_EQ(size[1], 2e-3);
  ASSERT_EQ(p.reals("radii").size(), 3u);
  EXPECT_DOUBLE_EQ(p.reals("radii")[0], 1e-3);
  EXPECT_DOUBLE_EQ(p.reals("radii")[1], 2e-3);
  EXPECT_DOUBLE_EQ(p.reals("radii")[2], 3e-6);
  EXPECT_EQ(p.str("packing"), "/data/runs/pack.h5");
  EXPECT_EQ(p.section("contact").real("stiffness"), 1e6);
  EXPECT_EQ(p.section("contact").real("friction"), 0.5);  // inner default
  ASSERT_EQ(p.records("walls").size(), 2u);
  EXPECT_EQ(p.records("walls")[0].str("name"), "top");
  EXPECT_EQ(p.records("walls")[0].real("stiffness"), 1.0);
  EXPECT_EQ(p.records("walls")[1].str("name"), "bottom");
  EXPECT_EQ(p.records("walls")[1].real("stiffness"), 2000.0);
  // Raw keeps the YAML tree with its locations for the component to check.
  const ConfigNode& extra = p.raw("extra");
  ASSERT_TRUE(extra.is_map());
  EXPECT_EQ(extra.find("any")->items()[1].text(), "2");
  EXPECT_EQ(extra.find("any")->items()[1].loc().line, 15);

  // Every value knows where it was written.
  EXPECT_EQ(p.loc("radius").line, 1);
  EXPECT_EQ(p.loc("radius").column, 9);
  EXPECT_EQ(p.loc("walls").line, 12);
  EXPECT_EQ(p.records("walls")[1].loc("stiffness").line, 14);
  for (const auto& [name, v] : p.values()) {
    EXPECT_TRUE(v.present) << name;
    EXPECT_FALSE(v.defaulted) << name;
  }
}

TEST(ParseParams, IntegerSpellings) {
  const ParamList decls = {Param::integer("n", "count")};
  auto n = [&](const std::string& text) { return parse_params(yaml("n: " + text), decls, kCtx).integer("n"); };
  EXPECT_EQ(n("42"), 42);
  EXPECT_EQ(n("-7"), -7);
  EXPECT_EQ(n("1e6"), 1000000);  // integral floating forms are fine
  EXPECT_EQ(n("9000000000"), 9000000000LL);  // 64-bit
  for (const char* bad : {"1.5", "12abc", "ten", "1e-3", "''"}) {
    InputError e = input_error_of([&] { parse_params(yaml(std::string("n: ") + bad), decls, kCtx); });
    EXPECT_EQ(e.key(), "n") << bad;
    EXPECT_TRUE(contains(e.message(), "is not an integer")) << bad << ": " << e.what();
    EXPECT_EQ(e.loc().line, 1) << bad;
    EXPECT_EQ(e.loc().column, 4) << bad;
  }
}

TEST(ParseParams, IntegerOutOfRangeIsRefused) {
  // strtoll clamps to INT64_MAX on overflow; a step count that silently
  // becomes 9223372036854775807 must not pass.
  const ParamList decls = {Param::integer("n", "count")};
  for (const char* bad : {"99999999999999999999", "-99999999999999999999", "1e19"}) {
    InputError e = input_error_of([&] { parse_params(yaml(std::string("n: ") + bad), decls, kCtx); });
    EXPECT_EQ(e.key(), "n") << bad;
    EXPECT_TRUE(contains(e.message(), "integer")) << bad << ": " << e.what();
  }
}

TEST(ParseParams, BooleanSpellings) {
  const ParamList decls = {Param::boolean("b", "flag")};
  auto b = [&](const std::string& text) { return parse_params(yaml("b: " + text), decls, kCtx).boolean("b"); };
  for (const char* t : {"true", "yes", "on"}) EXPECT_TRUE(b(t)) << t;
  for (const char* t : {"false", "no", "off"}) EXPECT_FALSE(b(t)) << t;
  for (const char* bad : {"maybe", "1", "0", "y"}) {
    InputError e = input_error_of([&] { parse_params(yaml(std::string("b: ") + bad), decls, kCtx); });
    EXPECT_TRUE(contains(e.message(), "is not true or false")) << bad << ": " << e.what();
    EXPECT_EQ(e.key(), "b");
  }
}

// ---------------------------------------------------------------------------
// Defaults, optional and required keys

TEST(ParseParams, DefaultsAreParsedAsSceneText) {
  Params p = parse_params(yaml("radius: 1 mm\n"), engine(), kCtx);
  EXPECT_EQ(p.real("damping"), 0.0);
  EXPECT_DOUBLE_EQ(p.real("gravity"), -9.81);
  EXPECT_EQ(p.integer("steps"), 10);
  EXPECT_FALSE(p.boolean("dead"));
  EXPECT_EQ(p.str("name"), "run one");
  EXPECT_EQ(p.str("integrator"), "verlet");
  EXPECT_DOUBLE_EQ(p.vec2("size")[0], 4e-3);
  EXPECT_DOUBLE_EQ(p.vec2("size")[1], 2e-3);
  ASSERT_EQ(p.reals("radii").size(), 1u);
  EXPECT_DOUBLE_EQ(p.reals("radii")[0], 1e-3);

  // The defaulted flag and the origin say where a value came from (written to
  // the output so a run can be reproduced).
  const auto& values = p.values();
  ASSERT_EQ(values.size(), engine().size());
  EXPECT_FALSE(values[0].second.defaulted);
  EXPECT_TRUE(values[1].second.defaulted);
  EXPECT_EQ(p.loc("gravity").file, "default of engine 'newton'.gravity");
  EXPECT_EQ(p.loc("gravity").line, 0);
}

TEST(ParseParams, GivenValueOverridesDefault) {
  Params p = parse_params(yaml("radius: 1 mm\ngravity: -1 m/s^2\nname: other\n"), engine(), kCtx);
  EXPECT_DOUBLE_EQ(p.real("gravity"), -1.0);
  EXPECT_EQ(p.str("name"), "other");
  EXPECT_EQ(p.loc("gravity").line, 2);
}

TEST(ParseParams, AbsentOptionalIsNotPresent) {
  Params p = parse_params(yaml("radius: 1 mm\n"), engine(), kCtx);
  EXPECT_FALSE(p.has("packing"));
  EXPECT_FALSE(p.has("extra"));
  EXPECT_TRUE(p.has("radius"));
  EXPECT_TRUE(p.has("damping"));  // defaulted counts as present
  EXPECT_FALSE(p.has("no_such_parameter"));
  // Reading an absent optional is a programming error, said plainly.
  std::string m = error_of([&] { p.str("packing"); });
  EXPECT_TRUE(contains(m, "check has() first")) << m;
  EXPECT_THROW(p.raw("extra"), Error);
}

TEST(ParseParams, MissingRequiredKeyIsNamed) {
  InputError e = input_error_of([] {
    parse_params(yaml("damping: 0.1\n"   // line 1
                      "steps: 5\n"),     // line 2
                 engine(), kCtx);
  });
  EXPECT_EQ(e.key(), "radius");
  EXPECT_TRUE(contains(e.message(), "missing required key in engine 'newton'")) << e.what();
  EXPECT_TRUE(contains(e.message(), "(particle radius)")) << e.what();  // the doc says what it is
  // Located at the mapping that lacks it.
  EXPECT_EQ(e.loc().file, "scene.yaml");
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_EQ(e.loc().column, 1);
}

TEST(ParseParams, NullMappingTakesDefaultsButStillNeedsRequiredKeys) {
  const ParamList defaults_only = {Param::real("damping", "1", "d").def("0.2")};
  ConfigNode root = yaml("engine:\n");  // written, but empty
  ASSERT_TRUE(root.find("engine")->is_null());
  Params p = parse_params(*root.find("engine"), defaults_only, kCtx);
  EXPECT_DOUBLE_EQ(p.real("damping"), 0.2);
  InputError e = input_error_of([] { parse_params(ConfigNode::null(SourceLoc{"scene.yaml", 4, 3}), engine(), kCtx); });
  EXPECT_EQ(e.key(), "radius");
  EXPECT_EQ(e.loc().line, 4);
}

TEST(ParseParams, NonMappingIsRefused) {
  InputError e = input_error_of([] { parse_params(*yaml("e: [1, 2]\n").find("e"), engine(), kCtx); });
  EXPECT_TRUE(contains(e.message(), "engine 'newton': expected a mapping of keys, got a list")) << e.what();
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_EQ(e.loc().column, 4);
}

// ---------------------------------------------------------------------------
// Unknown keys

TEST(ParseParams, MisspelledKeySuggestsTheNearest) {
  // A misspelled key is the commonest scene error; ignoring it would run the
  // simulation with the default instead of what the user wrote.
  InputError e = input_error_of([] {
    parse_params(yaml("radius: 9 mm\n"     // line 1
                      "dampnig: 0.1\n"),   // line 2
                 engine(), kCtx);
  });
  EXPECT_EQ(e.key(), "dampnig");
  EXPECT_EQ(e.loc().file, "scene.yaml");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 1);
  EXPECT_TRUE(contains(e.message(), "did you mean 'damping'")) << e.what();
  EXPECT_EQ(std::string(e.what()),
            "scene.yaml:2:1: 'dampnig': unknown key in engine 'newton'; did you mean 'damping'?");
}

TEST(ParseParams, MisspelledKeyInAnIndentedListItemHasItsColumn) {
  ConfigNode root = yaml(
      "engines:\n"             // 1
      "  - type: newton\n"     // 2
      "    radius: 1 mm\n"     // 3
      "    gravty: 0 m/s^2\n"); // 4
  InputError e = input_error_of(
      [&] { parse_params(root.find("engines")->items()[0], engine(), kCtx, {"type", "label"}); });
  EXPECT_EQ(e.key(), "gravty");
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.loc().column, 5);
  EXPECT_TRUE(contains(e.message(), "did you mean 'gravity'")) << e.what();
}

TEST(ParseParams, UnknownKeyWithNoNearNameListsTheValidKeys) {
  InputError e = input_error_of([] { parse_params(yaml("radius: 1 mm\ncolour: red\n"), engine(), kCtx); });
  EXPECT_EQ(e.key(), "colour");
  EXPECT_FALSE(contains(e.message(), "did you mean")) << e.what();
  EXPECT_TRUE(contains(e.message(), "valid keys: radius damping gravity steps")) << e.what();
}

TEST(ParseParams, UnknownKeyIsReportedBeforeTheMissingOneItReplaces) {
  // "radus" is both unknown and the reason "radius" is missing; the
  // misspelling is what to fix.
  InputError e = input_error_of([] { parse_params(yaml("radus: 9 mm\n"), engine(), kCtx); });
  EXPECT_EQ(e.key(), "radus");
  EXPECT_TRUE(contains(e.message(), "did you mean 'radius'")) << e.what();
}

TEST(ParseParams, ReservedKeysAreSkipped) {
  ConfigNode m = yaml("type: newton\nlabel: fast\nradius: 1 mm\n");
  EXPECT_NO_THROW(parse_params(m, engine(), kCtx, {"type", "label"}));
  InputError e = input_error_of([&] { parse_params(m, engine(), kCtx); });
  EXPECT_EQ(e.key(), "type");
}

// ---------------------------------------------------------------------------
// Wrong types, units and bounds

TEST(ParseParams, WrongKindOfValue) {
  struct Case {
    const char* yaml;
    const char* key;
    const char* message;
  } cases[] = {
      {"radius: [1 mm]", "radius", "expected a quantity in mm, got a list"},
      {"steps: {a: 1}", "steps", "expected an integer, got a mapping"},
      {"dead: [yes]", "dead", "expected true or false, got a list"},
      {"name: [a]", "name", "expected text, got a list"},
      {"integrator: {a: b}", "integrator", "expected one of the choices, got a mapping"},
      {"size: 4 mm", "size", "expected a list like [1 m, 2 m], got a single value"},
      {"size: [1 mm]", "size", "expected 2 components [x, y], got 1"},
      {"size: [1 mm, 2 mm, 3 mm]", "size", "expected 2 components [x, y], got 3"},
      {"radii: 1 mm", "radii", "got a single value"},
      {"packing: [a.h5]", "packing", "expected a file name, got a list"},
      {"contact: 5", "contact", "expected a mapping of keys, got a single value"},
      {"walls: {name: x}", "walls", "expected a list, got a mapping"},
  };
  for (const auto& c : cases) {
    // Fill in the other required keys so only the case under test fails.
    std::string text = std::string(c.yaml) + "\n";
    for (const char* k : {"radius: 1 mm", "steps: 1", "dead: no", "name: x", "integrator: euler",
                          "size: [1 m, 1 m]", "radii: []", "packing: p.h5", "contact: {stiffness: 1 N/m}",
                          "walls: []", "extra: ~"}) {
      std::string key = std::string(k).substr(0, std::string(k).find(':'));
      if (key != c.key) text += std::string(k) + "\n";
    }
    InputError e = input_error_of([&] { parse_params(yaml(text), all_types(), kCtx); });
    EXPECT_EQ(e.key(), c.key) << c.yaml;
    EXPECT_TRUE(contains(e.message(), c.message)) << c.yaml << ": " << e.what();
    EXPECT_EQ(e.loc().line, 1) << c.yaml;  // at the value, line 1
    EXPECT_GT(e.loc().column, 1) << c.yaml;
  }
}

TEST(ParseParams, WrongUnitSaysWhatDimensionWasExpected) {
  // "9 s" for a length: the error must say a length (m) was expected.
  InputError e = input_error_of([] {
    parse_params(yaml("damping: 0.1\n"    // line 1
                      "radius: 9 s\n"),   // line 2
                 engine(), kCtx);
  });
  EXPECT_EQ(e.key(), "radius");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 9);
  EXPECT_TRUE(contains(e.message(), "'9 s' has dimension s, expected m")) << e.what();
  EXPECT_TRUE(contains(e.message(), "like 'mm'")) << e.what();

  e = input_error_of([] { parse_params(yaml("radius: 1 mm\ngravity: 9.81 N\n"), engine(), kCtx); });
  EXPECT_EQ(e.key(), "gravity");
  EXPECT_TRUE(contains(e.message(), "expected m s^-2")) << e.what();
}

TEST(ParseParams, BareNumberForDimensionedParameterIsRefused) {
  // "radius: 9" could be metres or millimetres; refuse rather than guess.
  InputError e = input_error_of([] { parse_params(yaml("radius: 9\n"), engine(), kCtx); });
  EXPECT_EQ(e.key(), "radius");
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_EQ(e.loc().column, 9);
  EXPECT_TRUE(contains(e.message(), "'9' needs a unit of m (e.g. '9 mm')")) << e.what();

  // Each element of a list needs its unit too.
  e = input_error_of([] { parse_params(yaml("radius: 1 mm\nradii: [1 mm, 2]\n"), engine(), kCtx); });
  EXPECT_EQ(e.key(), "radii");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 15);
  EXPECT_TRUE(contains(e.message(), "needs a unit of m")) << e.what();
}

TEST(ParseParams, DimensionlessAcceptsBareNumbersAndPercent) {
  EXPECT_DOUBLE_EQ(parse_params(yaml("radius: 1 mm\ndamping: 0.3\n"), engine(), kCtx).real("damping"), 0.3);
  EXPECT_DOUBLE_EQ(parse_params(yaml("radius: 1 mm\ndamping: 30 %\n"), engine(), kCtx).real("damping"), 0.3);
}

TEST(ParseParams, NotANumberIsLocated) {
  InputError e = input_error_of([] { parse_params(yaml("radius: lots\n"), engine(), kCtx); });
  EXPECT_EQ(e.key(), "radius");
  EXPECT_EQ(e.loc().column, 9);
  EXPECT_TRUE(contains(e.message(), "'lots' is not a number")) << e.what();
}

TEST(ParseParams, InclusiveBoundsAcceptTheLimits) {
  for (const char* ok : {"0", "1", "0.5"})
    EXPECT_NO_THROW(parse_params(yaml(std::string("radius: 1 mm\ndamping: ") + ok + "\n"), engine(), kCtx)) << ok;
  for (const char* bad : {"1.5", "-0.1", "101 %"}) {
    InputError e = input_error_of(
        [&] { parse_params(yaml(std::string("radius: 1 mm\ndamping: ") + bad + "\n"), engine(), kCtx); });
    EXPECT_EQ(e.key(), "damping");
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_TRUE(contains(e.message(), std::string("'") + bad + "' is out of bounds: expected 0 <= damping <= 1"))
        << e.what();
  }
}

TEST(ParseParams, ExclusiveBoundRefusesTheLimitAndShowsItInTheDeclaredUnit) {
  InputError e = input_error_of([] { parse_params(yaml("radius: 0 mm\n"), engine(), kCtx); });
  EXPECT_EQ(e.key(), "radius");
  EXPECT_TRUE(contains(e.message(), "'0 mm' is out of bounds: expected 0 mm < radius")) << e.what();
  EXPECT_NO_THROW(parse_params(yaml("radius: 1 nm\n"), engine(), kCtx));

  ParamDecl phi = Param::real("phi", "", "fraction").bounds(0, 1);
  phi.max_exclusive = true;
  EXPECT_EQ(phi.bounds_text(), "0 <= phi < 1");
  const ParamList decls = {phi};
  e = input_error_of([&] { parse_params(yaml("phi: 1\n"), decls, kCtx); });
  EXPECT_TRUE(contains(e.message(), "expected 0 <= phi < 1")) << e.what();
  EXPECT_NO_THROW(parse_params(yaml("phi: 0\n"), decls, kCtx));
}

TEST(ParseParams, BoundsTextUsesTheDeclaredUnit) {
  // Bounds are SI internally, shown in the unit the user writes.
  EXPECT_EQ(Param::real("radius", "mm", "r").bounds(1e-3, 1e-2).bounds_text(), "1 mm <= radius <= 10 mm");
  EXPECT_EQ(Param::real("dt", "s", "step").above(0).at_most(1e-3).bounds_text(), "0 s < dt <= 0.001 s");
  EXPECT_EQ(Param::real("k", "N/m", "k").at_least(0).bounds_text(), "0 N/m <= k");
  EXPECT_EQ(Param::real("free", "m", "unbounded").bounds_text(), "");
}

TEST(ParseParams, IntegerAndListElementBounds) {
  InputError e = input_error_of([] { parse_params(yaml("radius: 1 mm\nsteps: 0\n"), engine(), kCtx); });
  EXPECT_EQ(e.key(), "steps");
  EXPECT_TRUE(contains(e.message(), "'0' is out of bounds: expected 1 <= steps")) << e.what();

  // A bad element is located at that element, not at the list.
  const ParamList decls = {Param::real_list("radii", "mm", "r").above(0)};
  e = input_error_of([&] { parse_params(yaml("radii: [1 mm, 2 mm, -1 mm]\n"), decls, kCtx); });
  EXPECT_EQ(e.key(), "radii");
  EXPECT_EQ(e.loc().line, 1);
  EXPECT_EQ(e.loc().column, 21);
  EXPECT_TRUE(contains(e.message(), "'-1 mm' is out of bounds: expected 0 mm < radii")) << e.what();
}

// ---------------------------------------------------------------------------
// Enum

TEST(ParseParams, EnumRefusesOthersAndSuggests) {
  InputError e = input_error_of([] { parse_params(yaml("radius: 1 mm\nintegrator: verlett\n"), engine(), kCtx); });
  EXPECT_EQ(e.key(), "integrator");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 13);
  EXPECT_TRUE(contains(e.message(), "'verlett' is not one of: verlet, euler, leapfrog (did you mean 'verlet'?)"))
      << e.what();

  e = input_error_of([] { parse_params(yaml("radius: 1 mm\nintegrator: runge-kutta\n"), engine(), kCtx); });
  EXPECT_TRUE(contains(e.message(), "is not one of: verlet, euler, leapfrog")) << e.what();
  EXPECT_FALSE(contains(e.message(), "did you mean")) << e.what();

  // Choices are case-sensitive, but the suggestion shows the right spelling.
  e = input_error_of([] { parse_params(yaml("radius: 1 mm\nintegrator: Euler\n"), engine(), kCtx); });
  EXPECT_TRUE(contains(e.message(), "did you mean 'euler'")) << e.what();
}

TEST(ParseParams, EnumDefaultIsValidatedToo) {
  const ParamList decls = {Param::enumeration("mode", {"a", "b"}, "m").def("c")};
  InputError e = input_error_of([&] { parse_params(yaml("{}"), decls, kCtx); });
  EXPECT_EQ(e.key(), "mode");
  EXPECT_EQ(e.loc().file, "default of engine 'newton'.mode");
}

TEST(ParseParams, BadDefaultIsReportedAsTheDefault) {
  // A default without its unit is a bug in the component, and must say so.
  const ParamList decls = {Param::real("g", "m/s^2", "gravity").def("9.81")};
  InputError e = input_error_of([&] { parse_params(yaml("{}"), decls, kCtx); });
  EXPECT_EQ(e.key(), "g");
  EXPECT_EQ(e.loc().file, "default of engine 'newton'.g");
  EXPECT_TRUE(contains(e.message(), "needs a unit")) << e.what();
}

TEST(ParamDecl, BadDeclaredUnitFailsAtRegistration) {
  EXPECT_THROW(Param::real("x", "furlong", "doc"), Error);
  EXPECT_THROW(Param::vec2("x", "m/s/s", "doc"), Error);
  EXPECT_NO_THROW(Param::real("x", "", "doc"));
}

TEST(ParamDecl, RequiredUnlessDefaultedOrOptional) {
  EXPECT_TRUE(Param::real("x", "m", "").required());
  EXPECT_FALSE(Param::real("x", "m", "").def("1 m").required());
  EXPECT_FALSE(Param::real("x", "m", "").opt().required());
}

// ---------------------------------------------------------------------------
// Path

TEST(ParseParams, PathIsRelativeToTheSceneFile) {
  // A scene is run from anywhere; its data files sit next to it.
  const ParamList decls = {Param::path("packing", "p")};
  auto path = [&](const std::string& text) {
    return parse_params(yaml("packing: " + text + "\n", "/data/runs/scene.yaml"), decls, kCtx).str("packing");
  };
  EXPECT_EQ(path("pack.h5"), "/data/runs/pack.h5");
  EXPECT_EQ(path("packs/a.h5"), "/data/runs/packs/a.h5");
  EXPECT_EQ(path("../packs/a.h5"), "/data/packs/a.h5");  // normalised
  EXPECT_EQ(path("./a.h5"), "/data/runs/a.h5");
  EXPECT_EQ(path("/abs/a.h5"), "/abs/a.h5");
}

TEST(ParseParams, PathInAnIncludedFileIsRelativeToThatFile) {
  TempDir dir;
  std::filesystem::create_directories(dir.file("base"));
  dir.write("base/common.yaml", "packing: data/pack.h5\n");
  std::string scene = dir.write("scene.yaml", "include: base/common.yaml\n");
  ConfigNode root = load_scene_file(scene).root;
  const ParamList decls = {Param::path("packing", "p")};
  std::string got = parse_params(root, decls, kCtx).str("packing");
  EXPECT_EQ(got, (std::filesystem::path(dir.path()) / "base/data/pack.h5").lexically_normal().string());
}

TEST(ParseParams, PathDefaultIsTakenVerbatim) {
  const ParamList decls = {Param::path("packing", "p").def("pack.h5")};
  Params p = parse_params(yaml("{}", "/data/runs/scene.yaml"), decls, kCtx);
  EXPECT_EQ(p.str("packing"), "pack.h5");
}

TEST(ParseParams, PathFromCommandLineSetIsRelativeToTheWorkingDirectory) {
  // --set packing=out/pack.h5 names a file from where the command was typed;
  // it must not be joined onto the text "command line --set packing=out".
  ConfigNode root = yaml("packing: pack.h5\n", "/data/runs/scene.yaml");
  apply_override(root, "packing=out/pack.h5");
  const ParamList decls = {Param::path("packing", "p")};
  EXPECT_EQ(parse_params(root, decls, kCtx).str("packing"), "out/pack.h5");
}

// ---------------------------------------------------------------------------
// Section and Records

const ParamList& sim() {
  static const ParamList p = {
      Param::section("contact",
                     {Param::real("stiffness", "N/m", "normal stiffness"),
                      Param::real("friction", "1", "friction coefficient").def("0.5").at_least(0)},
                     "contact law"),
      Param::section("output", {Param::integer("every", "steps between frames").def("100")}, "output").def("{}"),
      Param::records("walls",
                     {Param::string("name", "wall name"), Param::real("stiffness", "N/m", "wall stiffness").def("1 N/m")},
                     "walls")
          .def("[]"),
  };
  return p;
}

TEST(ParseParams, SectionErrorsAreLocatedInside) {
  InputError e = input_error_of([] {
    parse_params(yaml("contact:\n"              // 1
                      "  stiffness: 1e6 N/m\n"  // 2
                      "  frction: 0.5\n"),      // 3
                 sim(), "the scene");
  });
  EXPECT_EQ(e.key(), "frction");
  EXPECT_EQ(e.loc().line, 3);
  EXPECT_EQ(e.loc().column, 3);
  // The context names the path to the section.
  EXPECT_TRUE(contains(e.message(), "unknown key in the scene.contact; did you mean 'friction'?")) << e.what();

  e = input_error_of([] { parse_params(yaml("contact:\n  stiffness: 1e6 N\n"), sim(), "the scene"); });
  EXPECT_EQ(e.key(), "stiffness");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 14);
  EXPECT_TRUE(contains(e.message(), "has dimension m kg s^-2, expected kg s^-2")) << e.what();

  // Missing inside a section: located at the section's mapping.
  e = input_error_of([] { parse_params(yaml("contact:\n  friction: 0.2\n"), sim(), "the scene"); });
  EXPECT_EQ(e.key(), "stiffness");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 3);
  EXPECT_TRUE(contains(e.message(), "missing required key in the scene.contact")) << e.what();
}

TEST(ParseParams, SectionValuesAndDefaults) {
  Params p = parse_params(yaml("contact: {stiffness: 2 kN/m}\n"), sim(), "the scene");
  const Params& c = p.section("contact");
  EXPECT_EQ(c.real("stiffness"), 2000.0);
  EXPECT_EQ(c.real("friction"), 0.5);
  EXPECT_EQ(c.context(), "the scene.contact");
  EXPECT_EQ(c.where().line, 1);
  // A defaulted "{}" section still gets its inner defaults.
  EXPECT_EQ(p.section("output").integer("every"), 100);
  EXPECT_TRUE(p.records("walls").empty());
}

TEST(ParseParams, MissingSectionWithoutDefaultIsRequired) {
  InputError e = input_error_of([] { parse_params(yaml("{}"), sim(), "the scene"); });
  EXPECT_EQ(e.key(), "contact");
  EXPECT_TRUE(contains(e.message(), "missing required key in the scene (contact law)")) << e.what();
}

TEST(ParseParams, RecordsParseEachItem) {
  Params p = parse_params(yaml("contact: {stiffness: 1 N/m}\n"  // 1
                               "walls:\n"                       // 2
                               "  - name: top\n"                // 3
                               "  - name: bottom\n"             // 4
                               "    stiffness: 5 N/m\n"),       // 5
                          sim(), "the scene");
  const auto& walls = p.records("walls");
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[0].str("name"), "top");
  EXPECT_EQ(walls[0].real("stiffness"), 1.0);
  EXPECT_TRUE(walls[0].values()[1].second.defaulted);
  EXPECT_EQ(walls[1].str("name"), "bottom");
  EXPECT_EQ(walls[1].real("stiffness"), 5.0);
  EXPECT_EQ(walls[1].where().line, 4);
  EXPECT_EQ(walls[1].where().column, 5);
  EXPECT_EQ(walls[1].loc("stiffness").line, 5);
}

TEST(ParseParams, RecordErrorsPointAtTheBadItem) {
  InputError e = input_error_of([] {
    parse_params(yaml("contact: {stiffness: 1 N/m}\n"  // 1
                      "walls:\n"                       // 2
                      "  - name: top\n"                // 3
                      "  - name: bottom\n"             // 4
                      "    stiffness: 2 s\n"),         // 5
                 sim(), "the scene");
  });
  EXPECT_EQ(e.key(), "stiffness");
  EXPECT_EQ(e.loc().line, 5);
  EXPECT_EQ(e.loc().column, 16);

  e = input_error_of([] {
    parse_params(yaml("contact: {stiffness: 1 N/m}\n"  // 1
                      "walls:\n"                       // 2
                      "  - name: top\n"                // 3
                      "  - nmae: bottom\n"),           // 4
                 sim(), "the scene");
  });
  EXPECT_EQ(e.key(), "nmae");
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.loc().column, 5);
  EXPECT_TRUE(contains(e.message(), "unknown key in the scene.walls; did you mean 'name'?")) << e.what();

  // An item that is not a mapping.
  e = input_error_of([] {
    parse_params(yaml("contact: {stiffness: 1 N/m}\n"  // 1
                      "walls:\n"                       // 2
                      "  - name: top\n"                // 3
                      "  - bottom\n"),                 // 4
                 sim(), "the scene");
  });
  EXPECT_EQ(e.key(), "walls");
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_TRUE(contains(e.message(), "expected a mapping of keys, got a single value")) << e.what();

  // A required key missing in one item: located at that item.
  e = input_error_of([] {
    parse_params(yaml("contact: {stiffness: 1 N/m}\n"  // 1
                      "walls:\n"                       // 2
                      "  - name: top\n"                // 3
                      "  - stiffness: 1 N/m\n"),       // 4
                 sim(), "the scene");
  });
  EXPECT_EQ(e.key(), "name");
  EXPECT_EQ(e.loc().line, 4);
  EXPECT_EQ(e.loc().column, 5);
}

// ---------------------------------------------------------------------------
// Params accessors, error() and format()

TEST(Params, AccessorsCheckTheDeclaredType) {
  Params p = parse_params(yaml("radius: 9 mm\npacking: p.h5\n"), engine(), kCtx);
  // Reading with the wrong accessor is a programming error naming both types.
  std::string m = error_of([&] { p.integer("radius"); });
  EXPECT_TRUE(contains(m, "'radius' of engine 'newton' is real, read as int")) << m;
  m = error_of([&] { p.str("radius"); });
  EXPECT_TRUE(contains(m, "is real, read as string")) << m;
  m = error_of([&] { p.real("radiuss"); });
  EXPECT_TRUE(contains(m, "has no parameter 'radiuss'")) << m;
  EXPECT_THROW(p.vec2("radii"), Error);
  EXPECT_THROW(p.reals("size"), Error);
  // str() reads String, Enum and Path alike.
  EXPECT_EQ(p.str("name"), "run one");
  EXPECT_EQ(p.str("integrator"), "verlet");
  EXPECT_EQ(p.str("packing"), "p.h5");
}

TEST(Params, ValuesWhereAndContext) {
  ConfigNode root = yaml("engine:\n  radius: 9 mm\n");
  Params p = parse_params(*root.find("engine"), engine(), kCtx);
  EXPECT_EQ(p.context(), kCtx);
  EXPECT_EQ(p.where().line, 2);
  EXPECT_EQ(p.where().column, 3);
  // values() in declaration order.
  ASSERT_EQ(p.values().size(), engine().size());
  for (std::size_t i = 0; i < engine().size(); ++i) EXPECT_EQ(p.values()[i].first, engine()[i].name);
  EXPECT_EQ(p.values()[0].second.decl, &engine()[0]);
  // loc() of an unknown name falls back to the mapping.
  EXPECT_EQ(p.loc("nothing").line, 2);
}

TEST(Params, ErrorPointsAtTheNamedParameter) {
  // For checks across parameters ("r_min must be below r_max").
  Params p = parse_params(yaml("damping: 0.5\n"    // 1
                               "radius: 9 mm\n"),  // 2
                          engine(), kCtx);
  InputError e = p.error("radius", "must be below the box height");
  EXPECT_EQ(e.key(), "radius");
  EXPECT_EQ(e.loc().line, 2);
  EXPECT_EQ(e.loc().column, 9);
  EXPECT_EQ(e.message(), "must be below the box height");
  EXPECT_EQ(std::string(e.what()), "scene.yaml:2:9: 'radius': must be below the box height");
  // A defaulted parameter points at its default.
  EXPECT_EQ(p.error("gravity", "x").loc().file, "default of engine 'newton'.gravity");
}

TEST(Params, FormatWritesValuesInTheDeclaredUnit) {
  Params p = parse_params(yaml("radius: 0.009 m\nsteps: 42\ndead: on\n"), engine(), kCtx);
  auto fmt = [&](const std::string& name) {
    for (const auto& [n, v] : p.values())
      if (n == name) return Params::format(v);
    return std::string("?");
  };
  EXPECT_EQ(fmt("radius"), "9 mm");  // declared in mm
  EXPECT_EQ(fmt("steps"), "42");
  EXPECT_EQ(fmt("dead"), "true");
  EXPECT_EQ(fmt("integrator"), "verlet");
  EXPECT_EQ(fmt("size"), "[4 mm, 2 mm]");
  EXPECT_EQ(fmt("radii"), "[0.001 m]");
  EXPECT_EQ(fmt("packing"), "(absent)");

  Params s = parse_params(yaml("contact: {stiffness: 1 N/m}\nwalls: [{name: a}, {name: b}]\n"), sim(), "the scene");
  EXPECT_EQ(Params::format(s.values()[0].second), "{...}");
  EXPECT_EQ(Params::format(s.values()[2].second), "[2 items]");
}

// A component declaring a unit gouge cannot read is refused at registration,
// naming the component and the parameter; a Hertzian N/m^1.5 is readable.
struct HertzLikeLaw : Component {
  static const ParamList& params() {
    static const ParamList p = {Param::real("kn_h", "N/m^1.5", "Hertzian stiffness").def("1e10 N/m^1.5")};
    return p;
  }
  HertzLikeLaw(const Params&, Scene&) {}
};
struct BadUnitLaw : Component {
  static const ParamList& params() {
    static const ParamList p = {Param::real("kn_h", "N/furlong^1.5", "a unit gouge does not know")};
    return p;
  }
  BadUnitLaw(const Params&, Scene&) {}
};

TEST(Params, ADeclaredUnitGougeCannotReadNamesTheComponentAndTheParameter) {
  ComponentRegistry r;
  EXPECT_NO_THROW(r.add_engine<HertzLikeLaw>("hertz_like", "a law with a half-integer power"));
  try {
    r.add_engine<BadUnitLaw>("bad_law", "a law with a unit nobody knows");
    FAIL() << "a declared unit gouge cannot read was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("component 'bad_law'"), std::string::npos) << m;
    EXPECT_NE(m.find("parameter 'kn_h'"), std::string::npos) << m;
    EXPECT_NE(m.find("furlong"), std::string::npos) << m;
  }
}

}  // namespace

// The canonical text (what a resumed or branched run must match) names a
// file, not its spelling: a relative path from the working directory and
// the same file's absolute path agree.
TEST(ParseParams, CanonicalPathsAreAbsolute) {
  const std::string cwd = std::filesystem::current_path().string();
  Params rel = parse_params(yaml("radius: 1 mm\npacking: pack.h5\n", "scene.yaml"), engine(), kCtx);
  Params abs = parse_params(yaml("radius: 1 mm\npacking: " + cwd + "/sub/../pack.h5\n", "/elsewhere/scene.yaml"),
                            engine(), kCtx);
  EXPECT_EQ(rel.canonical(), abs.canonical());
  EXPECT_NE(rel.canonical().find("packing=" + cwd + "/pack.h5\n"), std::string::npos) << rel.canonical();
}
