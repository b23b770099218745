// The engine list is checked against the engines' declared contracts before
// step 0: a wrong order is an error naming both engines.
#include <gtest/gtest.h>

#include "gouge/engine.hpp"
#include "gouge/error.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

class Fake final : public Engine {
 public:
  explicit Fake(Contract c) : c_(std::move(c)) {}
  Contract contract() const override { return c_; }
  void step(Scene&) override {}

 private:
  Contract c_;
};

EngineSlot slot(const std::string& label, Contract c, int line) {
  EngineSlot s;
  s.type = label;
  s.label = label;
  s.loc = SourceLoc{"scene.yaml", line, 5};
  s.engine = std::make_unique<Fake>(std::move(c));
  return s;
}


const Contract kReset = {{res::force, Access::Reset}};
const Contract kAdd = {{res::force, Access::Accumulate}};
const Contract kIntegrate = {{res::force, Access::ReadFinal}, {res::velocity, Access::Write}, {res::position, Access::Write}};

TEST(EngineOrder, ResetThenAddThenIntegrateIsValid) {
  std::vector<EngineSlot> v;
  v.push_back(slot("reset", kReset, 1));
  v.push_back(slot("contacts", kAdd, 2));
  v.push_back(slot("gravity", kAdd, 3));
  v.push_back(slot("newton", kIntegrate, 4));
  EXPECT_NO_THROW(validate_engine_order(v));
}

// A Write of a resource that another engine adds to is refused, naming both.
TEST(EngineOrder, WritingWhatOthersAddToIsRefused) {
  std::vector<EngineSlot> v;
  v.push_back(slot("reset", kReset, 1));
  v.push_back(slot("contacts", kAdd, 2));
  v.push_back(slot("overwriter", {{res::force, Access::Write}}, 3));
  v.push_back(slot("newton", kIntegrate, 4));
  try {
    validate_engine_order(v);
    FAIL() << "accepted a write of a resource another engine adds to";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_NE(std::string(e.what()).find("'overwriter' writes particle.force, which engine 'contacts' adds to"),
              std::string::npos)
        << e.what();
  }
}

// A contact law needs this step's contact list (ReadFinal of `contacts`): one
// placed before the collider is refused.
TEST(EngineOrder, ALawBeforeTheColliderIsRefused) {
  const Contract law = {{res::contacts, Access::ReadFinal}, {res::force, Access::Accumulate}};
  const Contract collider = {{res::position, Access::Read}, {res::contacts, Access::Write}};
  std::vector<EngineSlot> v;
  v.push_back(slot("reset", kReset, 1));
  v.push_back(slot("law", law, 2));
  v.push_back(slot("collider", collider, 3));
  v.push_back(slot("newton", kIntegrate, 4));
  try {
    validate_engine_order(v);
    FAIL() << "accepted a law before the collider";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_NE(std::string(e.what()).find("'law' needs the final contacts"), std::string::npos) << e.what();
  }
  std::swap(v[1], v[2]);
  EXPECT_NO_THROW(validate_engine_order(v));
}

// A resource provided for others (healing's µ) that no engine reads is
// refused: the provider would have no effect. A law that reads it if
// present makes the scene valid.
TEST(EngineOrder, ProvidingWhatNobodyReadsIsRefused) {
  const Contract healing = {{"contact.mu", Access::Provide}};
  std::vector<EngineSlot> v;
  v.push_back(slot("law", {{"contact.mu", Access::Write}}, 1));  // writes µ itself, never reads it
  v.push_back(slot("healing", healing, 2));
  try {
    validate_engine_order(v);
    FAIL() << "accepted healing whose µ no engine reads";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 2);
    EXPECT_NE(std::string(e.what()).find("'healing' provides contact.mu for other engines, but no engine of this "
                                         "scene reads contact.mu"),
              std::string::npos)
        << e.what();
  }
  v[0] = slot("law", {{"contact.mu", Access::ReadOptional}}, 1);
  EXPECT_NO_THROW(validate_engine_order(v));
}

TEST(EngineOrder, AddingBeforeTheResetIsRefusedNamingBoth) {
  std::vector<EngineSlot> v;
  v.push_back(slot("contacts", kAdd, 7));
  v.push_back(slot("reset", kReset, 8));
  v.push_back(slot("newton", kIntegrate, 9));
  try {
    validate_engine_order(v);
    FAIL() << "accepted an accumulate before the reset";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 7);
    EXPECT_NE(std::string(e.what()).find("'contacts'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'reset'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("move"), std::string::npos) << e.what();
  }
}

TEST(EngineOrder, ForceProducerAfterTheIntegratorIsRefusedNamingBoth) {
  std::vector<EngineSlot> v;
  v.push_back(slot("reset", kReset, 1));
  v.push_back(slot("newton", kIntegrate, 2));
  v.push_back(slot("gravity", kAdd, 3));
  try {
    validate_engine_order(v);
    FAIL() << "accepted a force producer after the integrator";
  } catch (const InputError& e) {
    std::string m = e.what();
    EXPECT_EQ(e.loc().line, 3) << m;  // points at the engine to move
    EXPECT_NE(m.find("'newton'"), std::string::npos) << m;
    EXPECT_NE(m.find("'gravity'"), std::string::npos) << m;
    EXPECT_NE(m.find("particle.force"), std::string::npos) << m;
  }
}

TEST(EngineOrder, ResetThatDiscardsUnreadForcesIsRefused) {
  std::vector<EngineSlot> v;
  v.push_back(slot("reset", kReset, 1));
  v.push_back(slot("contacts", kAdd, 2));
  v.push_back(slot("reset_again", kReset, 3));
  v.push_back(slot("newton", kIntegrate, 4));
  EXPECT_THROW(validate_engine_order(v), InputError);
}

TEST(EngineOrder, NoResetAtAllIsRefused) {
  std::vector<EngineSlot> v;
  v.push_back(slot("gravity", kAdd, 1));
  v.push_back(slot("newton", kIntegrate, 2));
  try {
    validate_engine_order(v);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("force_resetter"), std::string::npos) << e.what();
  }
}

TEST(EngineOrder, PluginResourceNeedsAProducer) {
  std::vector<EngineSlot> v;
  v.push_back(slot("healing", {{"contact.age", Access::Read}}, 5));
  try {
    validate_engine_order(v);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 5);
    EXPECT_NE(std::string(e.what()).find("contact.age"), std::string::npos);
  }
  // With a producer anywhere in the list (last step's value is fine) it is valid.
  v.push_back(slot("law", {{"contact.age", Access::Write}}, 6));
  EXPECT_NO_THROW(validate_engine_order(v));
}

TEST(EngineOrder, AResetThatSkipsStepsIsRefused) {
  std::vector<EngineSlot> v;
  v.push_back(slot("reset", kReset, 1));
  v.back().every = 2;
  v.push_back(slot("gravity", kAdd, 2));
  v.push_back(slot("newton", kIntegrate, 3));
  try {
    validate_engine_order(v);
    FAIL() << "a reset every 2 steps was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 1);
    EXPECT_NE(std::string(e.what()).find("every 2 steps"), std::string::npos) << e.what();
  }
  v.front().every = 1;
  v[1].every = 5;  // a force producer that acts every 5 steps is a choice, not an error
  EXPECT_NO_THROW(validate_engine_order(v));
}

TEST(EngineOrder, DeadEnginesDoNotCount) {
  std::vector<EngineSlot> v;
  v.push_back(slot("reset", kReset, 1));
  v.push_back(slot("newton", kIntegrate, 2));
  v.push_back(slot("gravity", kAdd, 3));
  v.back().dead = true;
  EXPECT_NO_THROW(validate_engine_order(v));
}

// The same check through a real scene with real plugins: the error names the
// scene file and the line of the misplaced engine.
TEST(EngineOrder, SceneWithIntegratorBeforeGravityFailsAtLoad) {
  test::TempDir dir;
  std::string scene = dir.write("bad_order.yaml", R"(plugins: [integrator, body_force]
time: {dt: 1 ms}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [[0, 0, 0.01]]}
engines:
  - type: force_resetter
  - type: newton
  - type: body_force
    acceleration: [0 m/s^2, -9.81 m/s^2]
run: {steps: 10}
)");
  PluginManager pm;
  try {
    Simulation sim(scene, {}, pm);
    FAIL() << "a bad engine order was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, scene);
    EXPECT_EQ(e.loc().line, 8) << e.what();
    EXPECT_NE(std::string(e.what()).find("'newton'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'body_force'"), std::string::npos) << e.what();
  }
}

}  // namespace

// An engine whose writes no other engine reads has no effect: a warning
// naming it (not an error: a measurement may read what it writes). Core
// resources always have an effect; a reader removes the warning.
TEST(EngineOrder, AnEngineWhoseWritesNobodyReadsIsWarnedAbout) {
  std::vector<EngineSlot> v;
  v.push_back(slot("reset", kReset, 1));
  v.push_back(slot("ager", {{"contact.age", Access::Write}}, 2));
  v.push_back(slot("newton", kIntegrate, 3));
  const auto w = engines_without_effect(v);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("'ager' has no effect on the simulation: no other engine reads what it writes (contact.age)"),
            std::string::npos)
      << w[0];
  v.push_back(slot("user", {{"contact.age", Access::Read}}, 4));
  EXPECT_TRUE(engines_without_effect(v).empty());
}
