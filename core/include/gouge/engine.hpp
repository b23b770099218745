// Engines: the ordered steps of one timestep (collider, contact loop,
// integrator, healing updater, wall controller, ...). Each engine declares
// which resources it reads and writes; the core checks the order when the
// scene loads, before step 0, and names both engines when it is wrong.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "gouge/component.hpp"
#include "gouge/scene.hpp"

namespace gouge {

// Resources named by contracts. Core ones exist in every scene; plugin ones
// ("contact.age") must be written by some engine of the scene before anyone may
// read them.
namespace res {
inline const std::string position = "particle.position";  // x, y, theta
inline const std::string velocity = "particle.velocity";  // vx, vy, omega
inline const std::string force = "particle.force";        // fx, fy, torque
inline const std::string mass = "particle.mass";          // mass, inertia, radius
inline const std::string contacts = "contacts";           // the contact list itself
inline const std::string cell = "cell";
bool is_core(const std::string& r);
}  // namespace res

enum class Access {
  Read,        // reads the value as it is (may be last step's)
  ReadOptional,  // reads it if some engine of the scene provides it
  ReadFinal,   // needs this step's final value: every writer must come before
  Reset,       // sets it to a known state (e.g. forces to zero)
  Accumulate,  // adds to it: needs a Reset before, in the same step
  Write,       // overwrites or updates it
  Provide,     // writes it for other engines to read (a friction plugin's µ):
               // refused when no engine of the scene reads it, since the
               // writer would then have no effect
};
const char* to_string(Access a);

struct ResourceUse {
  std::string resource;
  Access access;
};
using Contract = std::vector<ResourceUse>;

// Keys every engine accepts besides its own parameters.
inline const std::vector<std::string> kEngineReservedKeys = {"type", "label", "every", "dead"};

class StateStore;

class Engine : public Component {
 public:
  // What this engine reads and writes each step.
  virtual Contract contract() const = 0;
  // Called once after every engine of the list is constructed and the order
  // validated: look up other engines' columns and quantities here. Add your
  // own columns and publish your quantities in the constructor, so that
  // engines earlier in the list see them in their setup.
  virtual void setup(Scene&) {}
  // One step. Must not throw for conditions a scene can cause without a bug;
  // physics errors (a blow-up) throw gouge::Error with context.
  virtual void step(Scene&) = 0;
  // Derived numbers printed at start and stored in the output (dt/dt_crit, κ, ...).
  virtual void report(const Scene&, Report&) const {}
  // The largest stable timestep this engine allows in the current state
  // (e.g. 2 sqrt(m/K) from contact stiffnesses); +inf if it sets no limit.
  // Checked when the scene loads and by the stability guard.
  virtual double critical_timestep(const Scene&) const { return std::numeric_limits<double>::infinity(); }
  // Elastic energy this engine holds in the current state (J): a contact
  // law's springs, ½ fn²/kn + ½ |fs|²/ks for a linear one. The stability
  // guard's energy account (stability_guard.hpp) adds it to the kinetic
  // energy; an engine that stores none keeps the default.
  virtual double stored_energy(const Scene&) const { return 0.0; }
  // True if this engine, when it runs with Scene::force_reset_pending set,
  // starts the particles' force sums itself (assigns where it would add)
  // and clears the flag. Only for an engine that touches the forces in no
  // other way before that; every other engine finds them zeroed
  // (settle_force_reset), as after a reset done at once.
  virtual bool starts_force_sums() const { return false; }
  // True if this engine may end the run by setting Scene::stop_request.
  virtual bool may_stop_run() const { return false; }
  // How far this engine has got towards ending the run, 0..1; < 0 if it does
  // not know (used for the progress bar).
  virtual double progress(const Scene&) const { return -1.0; }
  // Engine-internal state needed for an exact restart.
  virtual void save_state(StateStore&) const {}
  virtual void load_state(const StateStore&) {}
  // Called after load_state when the run branches from another run's state
  // (`gouge run --from`) under this scene's parameters, which may differ in
  // the branchable ones (ParamDecl::may_branch). Restart what belongs to the
  // old scene's plan, not to the physical state: a velocity program starts
  // its first segment now; a wall's accumulated displacement and work carry on.
  virtual void branch(Scene&) {}
};

// An engine in the list, with the attributes the core gives every engine.
struct EngineSlot {
  std::string type;   // component name
  std::string label;  // unique in the scene; defaults to type
  std::string plugin;
  std::int64_t every = 1;  // runs when step % every == 0
  bool dead = false;       // kept in the list but skipped
  SourceLoc loc;
  Params params;
  std::unique_ptr<Engine> engine;
  double seconds = 0.0;     // wall time spent
  std::int64_t calls = 0;
  // From the contract (note_force_users): whether the engine
  // touches the particles' forces other than by resetting them, and whether
  // it starts their sums itself (Engine::starts_force_sums).
  bool touches_force = false, starts_force_sums = false;
};

// Before slot e's step: carries out a pending force reset
// (Scene::force_reset_pending) if e touches the forces and does not start
// their sums itself. Returns whether it zeroed them.
inline bool settle_force_reset(Scene& s, const EngineSlot& e) {
  if (!s.force_reset_pending || !e.touches_force || e.starts_force_sums) return false;
  s.zero_forces();
  return true;
}

// Validates the order of an engine list. Throws InputError at the later
// engine's location naming both engines and how to fix it.
void validate_engine_order(const std::vector<EngineSlot>& engines);

// Fills each slot's touches_force and starts_force_sums from its engine.
void note_force_users(std::vector<EngineSlot>& engines);

// Engines without an effect on the scene: every resource an engine writes
// (writes, adds to, resets) is a plugin resource that no other engine reads
// (the core resources, positions, velocities and forces, always have an
// effect). One warning each, naming the engine and what nothing reads; a
// measurement or writer may still read it, so it is not an error. (An
// engine that provides a resource for others that no engine reads is
// refused by validate_engine_order.)
std::vector<std::string> engines_without_effect(const std::vector<EngineSlot>& engines);

}  // namespace gouge
