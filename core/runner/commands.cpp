// The subcommands of `gouge`.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "gouge/contract_check.hpp"
#include "gouge/engine.hpp"
#include "gouge/error.hpp"
#include "gouge/plugin_loader.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "gouge/units.hpp"
#include "gouge/version.hpp"
#include "progress.hpp"

namespace gouge::cli {
namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

LoadOptions load_options(const Args& a) {
  LoadOptions o;
  o.overrides = a.sets;
  o.output = a.output;
  o.threads = a.threads;
  return o;
}

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void print_contract(std::ostream& os, const Engine& e, const char* indent) {
  Contract c = e.contract();
  for (const auto& u : c) os << indent << to_string(u.access) << " " << u.resource << "\n";
}

void print_setup(std::ostream& os, const Simulation& sim) {
  os << "scene      " << sim.source.path;
  if (!sim.core.str("title").empty()) os << "  (" << sim.core.str("title") << ")";
  os << "\n";
  if (sim.source.files.size() > 1) {
    os << "includes  ";
    for (std::size_t i = 1; i < sim.source.files.size(); ++i) os << " " << sim.source.files[i].first;
    os << "\n";
  }
  os << "plugins   ";
  if (sim.plugin_names.empty()) os << " (none)";
  os << "\n";
  for (const auto& n : sim.plugin_names) os << "  " << n << "\n";
  os << "particles  " << sim.scene.size() << " in groups:";
  for (const auto& g : sim.scene.group_names) os << " " << g;
  os << "\n";
  os << "cell       period x " << format_in(sim.scene.cell.period[0], "m") << ", y "
     << format_in(sim.scene.cell.period[1], "m") << " (0 = not periodic)\n";
  os << "engines (in step order):\n";
  int k = 0;
  for (const auto& e : sim.engines) {
    os << "  " << ++k << ". " << e.label;
    if (e.label != e.type) os << " (" << e.type << ")";
    os << "  [plugin " << e.plugin << "]";
    if (e.every != 1) os << " every " << e.every << " steps";
    if (e.dead) os << " DEAD";
    os << "\n";
    print_contract(os, *e.engine, "       ");
  }
  os << "series     ";
  for (const auto& s : sim.series()) os << " " << s.name;
  os << "\n";
  os << "derived numbers:\n";
  for (const auto& d : sim.derived().items)
    os << "  " << d.name << " = " << fmt(d.value) << (d.unit.empty() ? "" : " " + d.unit) << "   " << d.note << "\n";
  os << "run        ";
  if (sim.run.steps) os << "steps " << *sim.run.steps << " ";
  if (sim.run.end_time) os << "time " << format_in(*sim.run.end_time, "s") << " ";
  os << "threads " << sim.run.threads << "\n";
  os << "output     " << sim.output.file << " (checkpoint " << sim.output.checkpoint << ")\n";
  for (const auto& w : sim.warnings) os << "warning: " << w << "\n";
}

}  // namespace

int cmd_check(const Args& a) {
  PluginManager pm;
  Simulation sim(a.positional[0], load_options(a), pm);
  if (a.json) {
    if (a.contracts > 0) throw Error("--json prints the scene; run --contracts without it");
    print_setup_json(std::cout, sim);
    return kOk;
  }
  print_setup(std::cout, sim);
  std::cout << "scene OK\n";
  if (a.contracts <= 0) return kOk;
  const std::int64_t step0 = sim.scene.step;
  const auto bad = check_contracts(sim, a.contracts);
  const auto n_reads = static_cast<std::size_t>(std::count_if(bad.begin(), bad.end(), [](const auto& v) { return v.read; }));
  const std::size_t n_writes = bad.size() - n_reads;
  std::cout << "contracts: " << sim.scene.step - step0 << " steps checked, " << n_writes << " undeclared write"
            << (n_writes == 1 ? "" : "s") << ", " << n_reads << " undeclared read" << (n_reads == 1 ? "" : "s") << "\n";
  for (const auto& v : bad) {
    if (v.read)
      std::cout << "  step " << v.step << ": engine '" << v.engine << "' reads " << v.resource << " (nudging it changed "
                << v.what << ") without declaring it in its contract\n";
    else
      std::cout << "  step " << v.step << ": engine '" << v.engine << "' changed " << v.what << " (resource "
                << v.resource << ") without declaring a write of " << v.resource << " in its contract\n";
  }
  return bad.empty() ? kOk : kFailed;
}

int cmd_run(const Args& a) {
  PluginManager pm;
  Simulation sim(a.positional[0], load_options(a), pm);
  if (!a.quiet) {
    std::cout << "gouge " << GOUGE_VERSION << " (commit " << gouge::git_commit() << ", " << GOUGE_SIMD_NAME << ")\n";
    print_setup(std::cout, sim);
    std::cout.flush();
  } else {
    for (const auto& w : sim.warnings) std::fprintf(stderr, "gouge: warning: %s\n", w.c_str());
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  ProgressDisplay progress(a.quiet, a.json_progress);
  RunLoopOptions opt;
  opt.resume = a.resume;
  opt.from = a.from;
  opt.no_clobber = a.no_clobber;
  opt.stop_signal = &g_signal;
  opt.on_progress = [&](const Progress& p) { progress(p); };
  opt.progress_interval = progress.interval();
  RunOutcome r = run_simulation(sim, opt);
  if (r.nothing_to_do) {
    std::fprintf(stderr, "gouge: nothing to resume: %s\n", r.message.c_str());
    return kOk;
  }
  std::ostringstream os;
  os << "engine timing:\n";
  for (const auto& e : sim.engines)
    os << "  " << e.label << "  " << fmt(e.seconds) << " s  (" << e.calls << " calls)\n";
  os << "steps " << r.steps_done << " in " << format_duration(r.wall_seconds);
  if (r.wall_seconds > 0) os << "  (" << fmt(static_cast<double>(r.steps_done) * static_cast<double>(sim.scene.size()) / r.wall_seconds) << " particle-steps/s)";
  os << "\n";
  os << "output " << sim.output.file << "\ncheckpoint " << sim.output.checkpoint << "\n";
  if (!a.quiet) std::cout << os.str();
  switch (r.status) {
    case RunOutcome::Status::Finished:
      if (!a.quiet)
        std::cout << "finished" << (sim.scene.stop_request.empty() ? "" : ": " + sim.scene.stop_request) << "\n";
      return kOk;
    case RunOutcome::Status::Interrupted:
      std::fprintf(stderr, "gouge: stopped by signal %d at step %lld; checkpoint written to %s (resume with --resume)\n",
                   r.signal, static_cast<long long>(sim.scene.step), sim.output.checkpoint.c_str());
      return 128 + r.signal;
    case RunOutcome::Status::Failed:
      std::fprintf(stderr, "gouge: run failed at step %lld: %s\noutput up to the failure is in %s\n",
                   static_cast<long long>(sim.scene.step), r.message.c_str(), sim.output.file.c_str());
      if (!r.failed_checkpoint.empty()) {
        const bool good = std::filesystem::exists(sim.output.checkpoint);
        std::fprintf(stderr, "the failed state is in %s (%s%s)\n", r.failed_checkpoint.c_str(),
                     good ? "the last good checkpoint is kept: " : "no good checkpoint was written before the failure",
                     good ? sim.output.checkpoint.c_str() : "");
      }
      return kFailed;
  }
  return kFailed;
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char b[8];
          std::snprintf(b, sizeof b, "\\u%04x", c);
          o += b;
        } else {
          o += c;
        }
    }
  }
  return o;
}

int cmd_plugins(const Args& a) {
  PluginManager pm;
  std::vector<LoadedPlugin> found;
  std::vector<std::pair<std::string, std::string>> refused;
  for (const auto& path : pm.discover()) {
    try {
      found.push_back(PluginManager::inspect(path));
    } catch (const Error& e) {
      refused.emplace_back(path, e.what());
    }
  }
  if (a.json) {
    std::cout << "{\"abi_version\": " << kPluginAbiVersion << ", \"search_path\": [";
    for (std::size_t i = 0; i < pm.search_path().size(); ++i)
      std::cout << (i ? ", " : "") << "\"" << json_escape(pm.search_path()[i]) << "\"";
    std::cout << "], \"plugins\": [";
    for (std::size_t i = 0; i < found.size(); ++i) {
      const auto& p = found[i];
      std::cout << (i ? ", " : "") << "{\"name\": \"" << json_escape(p.name) << "\", \"version\": \"" << json_escape(p.version)
                << "\", \"path\": \"" << json_escape(p.path) << "\", \"abi_version\": " << p.abi_version
                << ", \"summary\": \"" << json_escape(p.summary) << "\", \"components\": [";
      for (std::size_t j = 0; j < p.components.size(); ++j) {
        const auto& c = p.components[j];
        std::cout << (j ? ", " : "") << "{\"kind\": \"" << to_string(c.kind) << "\", \"name\": \"" << json_escape(c.name)
                  << "\", \"summary\": \"" << json_escape(c.summary) << "\"}";
      }
      std::cout << "]}";
    }
    std::cout << "], \"refused\": [";
    for (std::size_t i = 0; i < refused.size(); ++i)
      std::cout << (i ? ", " : "") << "{\"path\": \"" << json_escape(refused[i].first) << "\", \"reason\": \""
                << json_escape(refused[i].second) << "\"}";
    std::cout << "], \"shadowed\": [";
    const auto shadowed = pm.shadowed();
    for (std::size_t i = 0; i < shadowed.size(); ++i)
      std::cout << (i ? ", " : "") << "{\"path\": \"" << json_escape(shadowed[i].first) << "\", \"loaded_instead\": \""
                << json_escape(shadowed[i].second) << "\"}";
    std::cout << "]}\n";
    return kOk;
  }
  std::cout << "plugin ABI " << kPluginAbiVersion << "; search path:\n";
  for (const auto& d : pm.search_path()) std::cout << "  " << d << "\n";
  std::cout << "\n";
  for (const auto& p : found) {
    std::cout << p.name << " " << p.version << "  " << p.path << "\n  " << p.summary << "\n";
    for (const auto& c : p.components) std::cout << "    " << to_string(c.kind) << " " << c.name << ": " << c.summary << "\n";
  }
  std::cout << "built in:\n";
  for (const auto& c : builtin_components()) std::cout << "    " << to_string(c.kind) << " " << c.name << ": " << c.summary << "\n";
  for (const auto& [path, why] : refused) std::cout << "\nrefused " << path << ":\n  " << why << "\n";
  for (const auto& [path, used] : pm.shadowed())
    std::cout << "\nshadowed " << path << ":\n  another copy comes first on the search path and is the one loaded: "
              << used << "\n";
  return kOk;
}

namespace {
void print_params(std::ostream& os, const ParamList& params, const std::string& indent) {
  for (const auto& d : params) {
    os << indent << d.name << "  (" << to_string(d.type);
    if (!d.unit.empty()) os << ", " << d.unit;
    os << ")";
    if (d.deflt) os << "  default: " << (d.deflt->empty() ? "\"\"" : *d.deflt);
    else if (d.optional) os << "  optional";
    else os << "  REQUIRED";
    if (!d.bounds_text().empty()) os << "  bounds: " << d.bounds_text();
    if (!d.choices.empty()) {
      os << "  one of:";
      for (const auto& c : d.choices) os << " " << c;
    }
    if (d.branchable) os << "  [may change in a branch: run --from]";
    if (d.speed_only) os << "  [a speed setting, the same bits: may change on resume]";
    os << "\n" << indent << "    " << d.doc << "\n";
    if (d.sub) print_params(os, *d.sub, indent + "    ");
  }
}
}  // namespace

int cmd_describe(const Args& a) {
  if (a.json) return cmd_describe_json(a);
  const std::string& name = a.positional[0];
  if (name == "scene") {
    std::cout << "scene file: top-level keys\n";
    print_params(std::cout, scene_params(), "  ");
    return kOk;
  }
  PluginManager pm;
  bool any = false;
  std::vector<std::string> all_names;
  auto show = [&](const ComponentSpec& c) {
    any = true;
    std::cout << to_string(c.kind) << " '" << c.name << "' from plugin '" << c.plugin << "'\n  " << c.summary << "\nparameters:\n";
    print_params(std::cout, *c.params, "  ");
    if (!c.example.empty()) std::cout << "example:\n  - {type: " << c.name << ", " << c.example.substr(1) << "\n";
    if (c.kind == ComponentKind::Engine) {
      try {
        Scene scratch;
        std::string how;
        auto obj = build_for_contract(c, scratch, how);
        if (auto* e = dynamic_cast<Engine*>(obj.get())) {
          std::cout << "contract (" << how << "):\n";
          print_contract(std::cout, *e, "  ");
        }
      } catch (const std::exception&) {
        std::cout << "contract: depends on required parameters (see `gouge check` on a scene)\n";
      }
    }
    std::cout << "\n";
  };
  for (const auto& c : builtin_components()) {
    all_names.push_back(c.name);
    if (c.name == name) show(c);
  }
  std::string refused_why;  // a plugin of that name that was refused, and why
  for (const auto& path : pm.discover()) {
    LoadedPlugin lp;
    try {
      lp = PluginManager::inspect(path);
    } catch (const Error& e) {
      if (std::filesystem::path(path).filename() == "gouge_" + name + ".so") refused_why = e.what();
      continue;
    }
    all_names.push_back(lp.name);
    if (lp.name == name) {
      any = true;
      std::cout << "plugin '" << lp.name << "' " << lp.version << " (ABI " << lp.abi_version << ")\n  " << lp.path << "\n  "
                << lp.summary << "\n  provides:";
      for (const auto& c : lp.components) std::cout << " " << to_string(c.kind) << ":" << c.name;
      std::cout << "\n\n";
    }
    for (const auto& c : lp.components) {
      all_names.push_back(c.name);
      if (c.name == name) show(c);
    }
  }
  if (!any && !refused_why.empty()) throw Error("plugin '" + name + "' was found but refused: " + refused_why);
  if (!any) {
    std::string near = nearest(name, all_names);
    throw Error("nothing called '" + name + "' in the plugins found" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                " (`gouge plugins` lists everything)");
  }
  return kOk;
}

}  // namespace gouge::cli
