#include "gouge/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "gouge/reduce.hpp"
#include "gouge/thread_team.hpp"
#include "gouge/units.hpp"

namespace gouge {
namespace fs = std::filesystem;

const ParamList& scene_params() {
  static const ParamList p = {
      Param::integer("gouge", "scene format version").def("1").bounds(1, 1),
      Param::string("title", "a one-line description of the scene").def(""),
      Param::raw("plugins", "plugins to load, by name (file gouge_<name>.so) or path").def("[]"),
      Param::section("domain",
                     {
                         Param::real("period_x", "m", "periodic length along x; 0 = not periodic").def("0 m").at_least(0),
                         Param::real("period_y", "m", "periodic length along y; 0 = not periodic").def("0 m").at_least(0),
                         Param::records("flat_walls",
                                        {
                                            Param::string("name", "name of the wall (in published quantities)"),
                                            Param::vec2("point", "m", "a point on the wall line"),
                                            Param::vec2("normal", "", "normal pointing into the domain (normalised on load)"),
                                            Param::vec2("velocity", "m/s", "imposed velocity of the wall").def("[0 m/s, 0 m/s]"),
                                        },
                                        "smooth straight walls (for tests; gouge walls are rows of disks)")
                             .def("[]"),
                     },
                     "the simulation cell")
          .def("{}"),
      Param::section("time",
                     {
                         Param::real("dt", "s", "timestep; absent: dt_safety x the critical timestep at load").opt().above(0),
                         Param::real("dt_safety", "", "fraction of the critical timestep used when dt is absent").def("0.2").above(0).at_most(1),
                         Param::boolean("allow_supercritical_dt",
                                        "run even if dt exceeds the critical timestep (for stability studies)")
                             .def("false"),
                     },
                     "time stepping")
          .def("{}"),
      Param::raw("particles", "particle sources, in order: a list of {type: <generator>, ...}"),
      Param::raw("engines", "the ordered engine list: a list of {type: <engine>, label: ..., ...}"),
      Param::section(
          "run",
          {
              Param::integer("steps", "stop after this many steps in total").opt().at_least(0),
              Param::real("time", "s", "stop when simulated time reaches this").opt().at_least(0),
              Param::integer("threads", "worker threads (results are identical for any count)").def("1").bounds(1, 1024),
              Param::integer("parallel_min_items",
                             "loops over fewer rows than this run on one thread (a fork and join of the threads costs about a µs; "
                             "results are identical either way)")
                  .def("1024")
                  .at_least(0),
              Param::integer("guard_every",
                             "steps between stability checks (non-finite state, dt/dt_crit, overlaps, energy runaway)")
                  .def("100")
                  .at_least(1),
              Param::real("max_overlap", "",
                          "stop if a pair overlaps by more than this fraction of its smaller radius (0: off)")
                  .def("0.6")
                  .at_least(0),
              Param::real("energy_guard", "",
                          "stop if kinetic + elastic energy exceeds this factor x (its value at the first check + "
                          "the springs of the initial overlaps + |work put in since|) (0: off)")
                  .def("2")
                  .at_least(0),
          },
          "when to stop and how to run")
          .def("{}"),
      Param::section(
          "output",
          {
              Param::string("file", "HDF5 output file (relative to the working directory)").def("gouge.h5"),
              Param::string("checkpoint", "checkpoint file; default: <file stem>.ckpt.h5").def(""),
              Param::integer("every", "steps between series samples").def("100").at_least(1),
              Param::integer("snapshot_every", "steps between particle snapshots; 0: first and last only").def("0").at_least(0),
              Param::boolean("snapshot_contacts", "store the contact table in snapshots").def("true"),
              Param::real("flush_interval", "s", "wall time between flushes of the output file").def("60 s").above(0).at_most(60),
              Param::real("checkpoint_interval", "s", "wall time between checkpoints").def("30 min").above(0),
              Param::string("progress", "series shown live on the progress line").def(""),
              Param::raw("measure", "measurements: a list of {type: <measurement>, ...}").def("[]"),
              Param::raw("writers", "extra writers: a list of {type: <writer>, ...}").def("[]"),
          },
          "what to write")
          .def("{}"),
  };
  return p;
}

// ---- the built-in `inline` generator: particles listed in the scene --------
namespace {

class InlineParticles final : public Generator {
 public:
  static const ParamList& params() {
    static const ParamList p = {
        Param::string("group", "group the particles belong to").def("default"),
        Param::real("density", "kg/m^3", "material density").above(0),
        Param::enumeration("mass_model", {"disk", "sphere"}, "disk: m = ρπr²t, I = ½mr²; sphere: as YADE").def("disk"),
        Param::real("thickness", "m", "out-of-plane thickness t of disks").def("1 m").above(0),
        Param::string("unit", "length unit of plain numbers in `xyr`").def("m"),
        Param::raw("xyr", "particles as rows [x, y, radius]; plain numbers are in `unit`"),
        Param::vec2("velocity", "m/s", "initial velocity").def("[0 m/s, 0 m/s]"),
        Param::real("omega", "rad/s", "initial angular velocity").def("0 rad/s"),
        Param::string("blocked_dofs", "blocked degrees of freedom, letters of xyzXYZ").def(""),
    };
    return p;
  }
  InlineParticles(const Params& p, Scene&) : p_(p) {
    try {
      dofs_ = dof::parse(p.str("blocked_dofs"));
    } catch (const Error& e) {
      throw p.error("blocked_dofs", e.what());
    }
    try {
      Unit u = parse_unit(p.str("unit"));
      if (!(u.dim == parse_unit("m").dim)) throw Error("'" + p.str("unit") + "' is not a length unit");
      unit_ = u.factor;
    } catch (const Error& e) {
      throw p.error("unit", e.what());
    }
    const ConfigNode& rows = p.raw("xyr");
    if (!rows.is_sequence()) throw InputError(rows.loc(), "xyr", "expected a list of [x, y, radius] rows");
    for (const auto& row : rows.items()) {
      if (!row.is_sequence() || row.items().size() != 3)
        throw InputError(row.loc(), "xyr", "expected a row [x, y, radius]");
      std::array<double, 3> v{};
      for (int k = 0; k < 3; ++k) {
        const ConfigNode& c = row.items()[k];
        if (!c.is_scalar()) throw InputError(c.loc(), "xyr", "expected a number or a length");
        try {
          Quantity q = parse_quantity(c.text());
          if (q.had_unit && !(q.dim == parse_unit("m").dim)) throw Error("'" + c.text() + "' is not a length");
          v[k] = q.had_unit ? q.si : q.si * unit_;
        } catch (const InputError&) {
          throw;
        } catch (const Error& e) {
          throw InputError(c.loc(), "xyr", e.what());
        }
      }
      if (!(v[2] > 0)) throw InputError(row.items()[2].loc(), "xyr", "radius must be positive");
      xyr_.push_back(v);
    }
  }
  void generate(Scene& s) override {
    MassModel model = parse_mass_model(p_.str("mass_model"));
    std::int32_t g = s.add_group(p_.str("group"));
    std::size_t first = s.particles.append_rows(xyr_.size());
    auto vel = p_.vec2("velocity");
    for (std::size_t k = 0; k < xyr_.size(); ++k) {
      std::size_t i = first + k;
      auto& P = s.particles;
      P.col(s.p.x)[i] = xyr_[k][0];
      P.col(s.p.y)[i] = xyr_[k][1];
      P.col(s.p.radius)[i] = xyr_[k][2];
      P.col(s.p.vx)[i] = vel[0];
      P.col(s.p.vy)[i] = vel[1];
      P.col(s.p.omega)[i] = p_.real("omega");
      double m, I;
      mass_and_inertia(model, p_.real("density"), xyr_[k][2], p_.real("thickness"), m, I);
      P.col(s.p.mass)[i] = m;
      P.col(s.p.inertia)[i] = I;
      P.col(s.p.group)[i] = g;
      P.col(s.p.dofs)[i] = dofs_;
    }
  }

 private:
  Params p_;
  std::int32_t dofs_ = 0;
  double unit_ = 1.0;
  std::vector<std::array<double, 3>> xyr_;
};

// Two particles with the same centre have no contact normal: the contact
// law divides by their distance, and the run would fail on its first step
// with a non-finite force ("the timestep is probably too large"), which
// points the wrong way. They are almost always an input mistake (a line
// pasted twice, a packing concatenated with itself), so refuse them here,
// naming both. Sorting by x makes it O(N log N).
struct GeneratedRows {
  std::size_t first = 0, count = 0;
  const GeneratorSlot* slot = nullptr;
};

// The generator that made particle row `row`.
const GeneratedRows& generated_by(const std::vector<GeneratedRows>& made, std::size_t row) {
  for (const auto& g : made)
    if (row >= g.first && row < g.first + g.count) return g;
  return made.back();
}

void refuse_coincident_centres(const Scene& s, const std::vector<GeneratedRows>& made) {
  const auto& P = s.particles;
  const double* x = P.col(s.p.x).data();
  const double* y = P.col(s.p.y).data();
  const double* r = P.col(s.p.radius).data();
  const std::size_t n = P.size();
  if (n < 2) return;
  constexpr double kTol = 1e-9;  // of the smaller radius
  double rmax = 0;
  for (std::size_t i = 0; i < n; ++i) rmax = std::max(rmax, r[i]);
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b] || (x[a] == x[b] && a < b); });
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t i = order[a];
    for (std::size_t b = a + 1; b < n && x[order[b]] - x[i] <= kTol * rmax; ++b) {
      const std::size_t j = order[b];
      if (!(std::hypot(x[j] - x[i], y[j] - y[i]) <= kTol * std::min(r[i], r[j]))) continue;
      const std::size_t lo = std::min(i, j), hi = std::max(i, j);
      const GeneratedRows &g_lo = generated_by(made, lo), &g_hi = generated_by(made, hi);
      const std::string first = g_lo.slot == g_hi.slot ? "its particle " + std::to_string(lo - g_lo.first + 1)
                                                        : "particle " + std::to_string(lo - g_lo.first + 1) + " of generator '" +
                                                              g_lo.slot->label + "' (" + g_lo.slot->loc.str() + ")";
      char at[96];
      std::snprintf(at, sizeof at, "(%.9g, %.9g) m", x[hi], y[hi]);
      throw InputError(g_hi.slot->loc, g_hi.slot->label,
                       "particle " + std::to_string(hi - g_hi.first + 1) + " has the same centre " + at + " as " + first +
                           ": two particles cannot share a centre (their contact has no normal)");
    }
  }
}

// A flat wall is a half-plane: a particle whose centre lies behind it (on
// the side its normal points away from) is inside the wall, and its first
// contact force would throw it out at the wall's full stiffness. Almost
// always a wall placed or oriented by mistake: refuse, naming both.
void refuse_particles_behind_walls(const Scene& s, const std::vector<GeneratedRows>& made,
                                   const std::vector<Params>& wall_records) {
  const auto& P = s.particles;
  const double* x = P.col(s.p.x).data();
  const double* y = P.col(s.p.y).data();
  for (std::size_t w = 0; w < s.flat_walls.size(); ++w) {
    const FlatWall& fw = s.flat_walls[w];
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double d = (x[i] - fw.point[0]) * fw.normal[0] + (y[i] - fw.point[1]) * fw.normal[1];
      if (d >= 0) continue;
      const GeneratedRows* g = &generated_by(made, i);
      char at[128];
      std::snprintf(at, sizeof at, "its centre (%.9g, %.9g) m is %.6g m behind the wall", x[i], y[i], -d);
      throw InputError(wall_records[w].where(), "flat_walls",
                       "particle " + std::to_string(i - g->first + 1) + " of generator '" + g->slot->label + "' (" +
                           g->slot->loc.str() + ") lies behind flat wall '" + fw.name + "': " + at +
                           " (a wall's normal points into the domain)");
    }
  }
}

}  // namespace

const std::vector<ComponentSpec>& builtin_components() {
  static const std::vector<ComponentSpec> specs = [] {
    ComponentRegistry reg;
    reg.add_generator<InlineParticles>("inline", "particles listed in the scene file as [x, y, radius] rows");
    auto v = reg.specs();
    for (auto& s : v) s.plugin = "(core)";
    return v;
  }();
  return specs;
}

// ---------------------------------------------------------------------------
namespace {

const ComponentSpec* find_component(const PluginManager& pm, ComponentKind kind, const std::string& name) {
  for (const auto& s : builtin_components())
    if (s.kind == kind && s.name == name) return &s;
  return pm.find(kind, name);
}

// Runs f; an Error it throws without a scene location becomes an InputError
// at `loc` naming `key`, its message prefixed by "<who>: " (nothing when
// `who` is empty). One helper for every place where the load calls into a
// component.
template <class F>
void located(const SourceLoc& loc, const std::string& key, const std::string& who, F&& f) {
  try {
    f();
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(loc, key, who.empty() ? std::string(e.what()) : who + ": " + e.what());
  }
}

// "unknown engine type 'x'" with a suggestion and, if some plugin on the
// search path provides it, which one to add.
[[noreturn]] void unknown_component(const PluginManager& pm, ComponentKind kind, const ConfigNode& type_node) {
  const std::string& name = type_node.text();
  std::vector<std::string> names = pm.names(kind);
  for (const auto& s : builtin_components())
    if (s.kind == kind) names.push_back(s.name);
  std::string msg = std::string("unknown ") + to_string(kind) + " type '" + name + "'";
  std::string provider;
  for (const auto& path : pm.discover()) {
    try {
      LoadedPlugin lp = PluginManager::inspect(path);
      for (const auto& c : lp.components)
        if (c.kind == kind && c.name == name) provider = lp.name;
    } catch (const Error&) {
      // a broken library on the path is not this scene's problem
    }
    if (!provider.empty()) break;
  }
  if (!provider.empty()) {
    msg += ": it is provided by plugin '" + provider + "', which this scene does not load; add it to `plugins:`";
  } else {
    std::string near = nearest(name, names);
    if (!near.empty()) {
      msg += "; did you mean '" + near + "'?";
    } else if (names.empty()) {
      msg += " (the loaded plugins provide none)";
    } else {
      msg += "; the loaded plugins provide:";
      for (const auto& n : names) msg += " " + n;
    }
  }
  throw InputError(type_node.loc(), "type", msg);
}

// EngineSlot keeps the object in `engine`; the generic builder fills this, then it is moved into an EngineSlot.
struct EngineBuildSlot : Slot<Engine> {
  std::int64_t every = 1;
  bool dead = false;
};

template <class T, class SlotT>
std::vector<SlotT> build_list(const ConfigNode& list, const std::string& what, ComponentKind kind,
                              const std::vector<std::string>& reserved, const PluginManager& pm, Scene& scene) {
  std::vector<SlotT> out;
  if (list.is_null()) return out;
  if (!list.is_sequence()) throw InputError(list.loc(), what, "expected a list of {type: ..., ...} items");
  for (const auto& item : list.items()) {
    if (!item.is_map()) throw InputError(item.loc(), what, "expected a mapping with a `type` key");
    const ConfigNode* type = item.find("type");
    if (!type || !type->is_scalar() || type->text().empty())
      throw InputError(item.loc(), "type", std::string("each ") + to_string(kind) + " needs a `type`");
    const ComponentSpec* spec = find_component(pm, kind, type->text());
    if (!spec) unknown_component(pm, kind, *type);
    SlotT slot;
    slot.type = spec->name;
    slot.plugin = spec->plugin;
    slot.loc = item.loc();
    const ConfigNode* label = item.find("label");
    if (label && label->is_scalar() && !label->text().empty()) {
      slot.label = label->text();
      for (const auto& other : out)
        if (other.label == slot.label)
          throw InputError(label->loc(), "label",
                           "two " + what + " items are labelled '" + slot.label + "'; give each a unique `label`");
    } else {
      // Unlabelled: the type, then type_2, type_3, ... for repeats.
      auto taken = [&](const std::string& l) {
        for (const auto& other : out)
          if (other.label == l) return true;
        return false;
      };
      slot.label = spec->name;
      for (int k = 2; taken(slot.label); ++k) slot.label = spec->name + "_" + std::to_string(k);
    }
    std::string ctx = std::string(to_string(kind)) + " '" + slot.label + "'";
    slot.params = parse_params(item, *spec->params, ctx, reserved);
    slot.params.set_label(slot.label);
    located(item.loc(), slot.label, ctx, [&] {
      auto obj = spec->create(slot.params, scene);
      T* typed = dynamic_cast<T*>(obj.get());
      if (!typed) throw Error("plugin '" + spec->plugin + "' registered '" + spec->name + "' with the wrong kind");
      obj.release();
      slot.object.reset(typed);
    });
    if constexpr (std::is_same_v<SlotT, EngineBuildSlot>) {
      if (const ConfigNode* ev = item.find("every")) {
        char* end = nullptr;
        slot.every = std::strtoll(ev->text().c_str(), &end, 10);
        if (!ev->is_scalar() || *end || slot.every < 1)
          throw InputError(ev->loc(), "every", "expected a whole number of steps >= 1");
      }
      if (const ConfigNode* dv = item.find("dead")) {
        static const ParamList dead_decl = {Param::boolean("dead", "skip this engine")};
        ConfigNode m = ConfigNode::map(item.loc());
        m.set("dead", dv->loc(), *dv);
        slot.dead = parse_params(m, dead_decl, ctx).boolean("dead");
      }
    }
    out.push_back(std::move(slot));
  }
  return out;
}

}  // namespace

Simulation::Simulation(const std::string& scene_path, const LoadOptions& options, PluginManager& plugins) {
  source = load_scene_file(scene_path);
  for (const auto& s : options.overrides) apply_override(source.root, s);
  resolved_yaml = source.root.to_yaml();
  build(plugins, options);
}

// The load's phases, in order: each reads its part of the scene and fills
// its part of the simulation; errors name the scene line.
void Simulation::build(PluginManager& plugins, const LoadOptions& options) {
  core = parse_params(source.root, scene_params(), "the scene");
  load_plugins(plugins);
  read_settings(options);
  make_particles(plugins);
  make_engines(plugins);
  choose_timestep();
  make_outputs(plugins);
  guard_.setup(*this, run.guard);  // after every engine published its work quantities
}

namespace {
// Keys every generator, measurement and writer accepts besides its own.
const std::vector<std::string> kReservedKeys = {"type", "label"};
}  // namespace

// Plugins: exactly those the scene lists.
void Simulation::load_plugins(PluginManager& plugins) {
  const ConfigNode& plist = core.raw("plugins");
  if (!plist.is_sequence() && !plist.is_null()) throw InputError(plist.loc(), "plugins", "expected a list of plugin names");
  if (!plist.is_sequence()) return;
  for (const auto& item : plist.items()) {
    if (!item.is_scalar() || item.text().empty()) throw InputError(item.loc(), "plugins", "expected a plugin name");
    located(item.loc(), "plugins", "", [&] {
      std::string name = item.text();
      if (name.find('/') != std::string::npos && fs::path(name).is_relative() && item.loc().line > 0)
        name = (fs::path(item.loc().file).parent_path() / name).string();
      plugin_names.push_back(plugins.load(name).name);
    });
  }
}

// Domain, time, run, output.
void Simulation::read_settings(const LoadOptions& options) {
  const Params& dom = core.section("domain");
  scene.cell.period[0] = dom.real("period_x");
  scene.cell.period[1] = dom.real("period_y");
  for (const auto& w : dom.records("flat_walls")) {
    FlatWall fw;
    fw.name = w.str("name");
    auto pt = w.vec2("point"), nrm = w.vec2("normal"), vel = w.vec2("velocity");
    double len = std::hypot(nrm[0], nrm[1]);
    if (!(len > 0)) throw w.error("normal", "the normal must not be zero");
    fw.point[0] = pt[0];
    fw.point[1] = pt[1];
    fw.normal[0] = nrm[0] / len;
    fw.normal[1] = nrm[1] / len;
    fw.velocity[0] = vel[0];
    fw.velocity[1] = vel[1];
    scene.flat_walls.push_back(fw);
  }
  const Params& tp = core.section("time");
  run.guard.allow_supercritical = tp.boolean("allow_supercritical_dt");
  if (tp.has("dt")) scene.dt = tp.real("dt");

  const Params& r = core.section("run");
  if (r.has("steps")) run.steps = r.integer("steps");
  if (r.has("time")) run.end_time = r.real("time");
  run.threads = options.threads > 0 ? options.threads : static_cast<int>(r.integer("threads"));
  run.guard_every = r.integer("guard_every");
  run.guard.max_overlap = r.real("max_overlap");
  run.guard.energy_factor = r.real("energy_guard");
  scene.threads = run.threads;
  team().resize(run.threads);
  set_parallel_min_items(static_cast<std::size_t>(r.integer("parallel_min_items")));

  const Params& o = core.section("output");
  output.file = options.output.empty() ? o.str("file") : options.output;
  output.checkpoint = o.str("checkpoint");
  if (output.checkpoint.empty()) {
    fs::path f(output.file);
    output.checkpoint = (f.parent_path() / (f.stem().string() + ".ckpt.h5")).string();
  }
  output.every = o.integer("every");
  output.snapshot_every = o.integer("snapshot_every");
  output.snapshot_contacts = o.boolean("snapshot_contacts");
  output.flush_interval = o.real("flush_interval");
  output.checkpoint_interval = o.real("checkpoint_interval");
  output.progress = o.str("progress");
}

// Particles: the generators in order, then the checks on what they made.
void Simulation::make_particles(PluginManager& plugins) {
  generators = build_list<Generator, GeneratorSlot>(core.raw("particles"), "particles", ComponentKind::Generator,
                                                    kReservedKeys, plugins, scene);
  std::vector<GeneratedRows> made;
  for (auto& g : generators) {
    const std::size_t before = scene.particles.size();
    located(g.loc, g.label, "generator '" + g.label + "'", [&] { g.object->generate(scene); });
    made.push_back({before, scene.particles.size() - before, &g});
  }
  refuse_coincident_centres(scene, made);
  refuse_particles_behind_walls(scene, made, core.section("domain").records("flat_walls"));
  scene.assign_uids();
}

// Engines: built, order-checked, then set up.
void Simulation::make_engines(PluginManager& plugins) {
  auto built = build_list<Engine, EngineBuildSlot>(core.raw("engines"), "engines", ComponentKind::Engine,
                                                   kEngineReservedKeys, plugins, scene);
  for (auto& b : built) {
    EngineSlot e;
    e.type = b.type;
    e.label = b.label;
    e.plugin = b.plugin;
    e.loc = b.loc;
    e.params = std::move(b.params);
    e.engine = std::move(b.object);
    e.every = b.every;
    e.dead = b.dead;
    engines.push_back(std::move(e));
  }
  if (engines.empty()) throw InputError(source.root.loc(), "engines", "the engine list is empty");
  validate_engine_order(engines);
  note_force_users(engines);
  warnings = engines_without_effect(engines);
  for (auto& e : engines) located(e.loc, e.label, "engine '" + e.label + "'", [&] { e.engine->setup(scene); });
  if (!run.steps && !run.end_time) {
    bool can_stop = false;
    for (const auto& e : engines) can_stop = can_stop || (!e.dead && e.engine->may_stop_run());
    const Params& r = core.section("run");
    if (!can_stop)
      throw InputError(r.where().line > 0 ? r.where() : source.root.loc(), "run",
                       "say when to stop: give run.steps or run.time (no engine of this scene ends the run by itself)");
  }
}

// Timestep: given, or a safety fraction of the critical one; never above
// critical unless the scene says so.
void Simulation::choose_timestep() {
  const Params& tp = core.section("time");
  double crit = critical_timestep();
  if (!tp.has("dt")) {
    if (!std::isfinite(crit))
      throw InputError(tp.where(), "dt", "no engine of this scene gives a critical timestep; give time.dt");
    scene.dt = tp.real("dt_safety") * crit;
  } else if (scene.dt > crit && !run.guard.allow_supercritical) {
    throw InputError(tp.loc("dt"), "dt",
                     "dt = " + format_in(scene.dt, "s") + " is above the critical timestep " + format_in(crit, "s") +
                         " (dt/dt_crit = " + std::to_string(scene.dt / crit) +
                         "); lower it, omit it to use dt_safety x dt_crit, or set time.allow_supercritical_dt: true");
  }
}

// Measurements (their series named once each) and writers.
void Simulation::make_outputs(PluginManager& plugins) {
  const Params& o = core.section("output");
  measurements = build_list<Measurement, MeasurementSlot>(o.raw("measure"), "output.measure",
                                                          ComponentKind::Measurement, kReservedKeys, plugins, scene);
  std::vector<std::string> seen = {"time", "step"};
  for (auto& m : measurements) {
    located(m.loc, m.label, "measurement '" + m.label + "'", [&] { m.object->setup(scene); });
    m.series = m.object->series();
    for (const auto& s : m.series) {
      for (const auto& n : seen)
        if (n == s.name)
          throw InputError(m.loc, m.label, "series '" + s.name + "' is produced twice; give one measurement a prefix");
      seen.push_back(s.name);
    }
  }
  if (!output.progress.empty()) {
    bool found = false;
    for (const auto& n : seen) found = found || n == output.progress;
    if (!found)
      throw InputError(o.loc("progress"), "progress",
                       "no measurement produces series '" + output.progress + "'" +
                           (nearest(output.progress, seen).empty() ? "" : "; did you mean '" + nearest(output.progress, seen) + "'?"));
  }
  writers = build_list<Writer, WriterSlot>(o.raw("writers"), "output.writers", ComponentKind::Writer, kReservedKeys,
                                           plugins, scene);
}

namespace {
double clock_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

void Simulation::step() {
  // One clock reading per engine: an engine's end is the next one's start
  // (two readings per engine were 1-2 % of a step at 1e3 disks).
  const double t_step = clock_seconds();
  double t0 = t_step;
  for (auto& e : engines) {
    if (e.dead || scene.step % e.every != 0) continue;
    settle_force_reset(scene, e);  // (timed as the engine's)
    e.engine->step(scene);
    const double t1 = clock_seconds();
    e.seconds += t1 - t0;
    t0 = t1;
    ++e.calls;
  }
  // What reads the forces between steps (outputs, the guard) sees the reset.
  if (scene.force_reset_pending) {
    scene.zero_forces();
    t0 = clock_seconds();  // the step's, no engine's
  }
  scene.time += scene.dt;
  scene.step += 1;
  cost.stepping_seconds += t0 - t_step;
  ++cost.steps;
}

double Simulation::critical_timestep() const {
  double crit = std::numeric_limits<double>::infinity();
  for (const auto& e : engines)
    if (!e.dead) crit = std::min(crit, e.engine->critical_timestep(scene));
  return crit;
}

bool Simulation::finished() const {
  if (!scene.stop_request.empty()) return true;
  if (run.steps && scene.step >= *run.steps) return true;
  // Half a step of tolerance so round-off in time += dt cannot add a step.
  if (run.end_time && scene.time >= *run.end_time - 0.5 * scene.dt) return true;
  return false;
}

double Simulation::progress() const {
  double f = 0.0;
  if (run.steps && *run.steps > 0) f = std::max(f, static_cast<double>(scene.step) / static_cast<double>(*run.steps));
  if (run.end_time && *run.end_time > 0) f = std::max(f, scene.time / *run.end_time);
  for (const auto& e : engines)
    if (!e.dead && e.engine->may_stop_run()) f = std::max(f, e.engine->progress(scene));
  return std::min(1.0, f);
}

std::vector<SeriesSpec> Simulation::series() const {
  std::vector<SeriesSpec> s = {{"time", "s", "simulated time"}, {"step", "", "step number"}};
  for (const auto& m : measurements) s.insert(s.end(), m.series.begin(), m.series.end());
  return s;
}

void Simulation::sample(std::vector<double>& row) const {
  std::size_t n = 2;
  for (const auto& m : measurements) n += m.series.size();
  row.assign(n, 0.0);
  row[0] = scene.time;
  row[1] = static_cast<double>(scene.step);
  std::size_t k = 2;
  for (const auto& m : measurements) {
    m.object->sample(scene, row.data() + k);
    k += m.series.size();
  }
}

void Simulation::guard() { guard_.check(*this); }

Report Simulation::derived() const {
  Report r;
  r.add("particles", static_cast<double>(scene.size()), "", "number of particles");
  r.add("dt", scene.dt, "s", "timestep");
  double crit = critical_timestep();
  if (std::isfinite(crit)) {
    r.add("dt_crit", crit, "s", "critical timestep from the current contact stiffnesses and masses");
    r.add("dt/dt_crit", scene.dt / crit, "", "must stay below 1 (dt_crit is the conservative sqrt(m/K) estimate)");
  }
  for (const auto& g : generators) g.object->report(scene, r);
  for (const auto& e : engines) e.engine->report(scene, r);
  guard_.report(r);
  return r;
}

namespace {
std::string engine_header(const EngineSlot& e) {
  return "engine " + e.type + " " + e.label + " every " + std::to_string(e.every) + (e.dead ? " dead" : "") + ":";
}
}  // namespace

std::string Simulation::state_defining_yaml(bool for_branch, bool skip_defaulted) const {
  // In SI, from the parsed parameters: equal exactly when the scenes mean the same.
  std::string s = "plugins:";
  for (const auto& p : plugin_names) s += " " + p;
  s += "\ndomain:\n" + core.section("domain").canonical(for_branch, skip_defaulted);
  s += "time:\n" + core.section("time").canonical(for_branch, skip_defaulted);
  for (const auto& g : generators) s += "particles " + g.type + " " + g.label + ":\n" + g.params.canonical(for_branch, skip_defaulted);
  for (const auto& e : engines) s += engine_header(e) + "\n" + e.params.canonical(for_branch, skip_defaulted);
  return s;
}

std::string Simulation::without_speed_settings(const std::string& state) const {
  std::map<std::string, std::vector<std::string>> keys;  // section header -> speed settings
  for (const auto& e : engines) {
    auto names = e.params.speed_only_names();
    if (!names.empty()) keys[engine_header(e)] = std::move(names);
  }
  std::string out, line;
  const std::vector<std::string>* in = nullptr;
  std::size_t at = 0;
  while (at < state.size()) {
    const std::size_t end = state.find('\n', at);
    line = state.substr(at, end == std::string::npos ? std::string::npos : end - at);
    at = end == std::string::npos ? state.size() : end + 1;
    if (!line.empty() && line.back() == ':' && line.find('=') == std::string::npos) {
      const auto k = keys.find(line);
      in = k == keys.end() ? nullptr : &k->second;
    } else if (in) {
      const auto eq = line.find('=');
      if (eq != std::string::npos && std::find(in->begin(), in->end(), line.substr(0, eq)) != in->end()) continue;
    }
    out += line;
    if (end != std::string::npos) out += "\n";
  }
  return out;
}

}  // namespace gouge
