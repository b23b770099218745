// `gouge describe --json [NAME]`: every component's declaration as JSON, the
// machine-readable form of `gouge describe`. It is what scripts/gen_docs.py
// turns into the generated parts of docs/plugins.md (the parameter tables,
// the contracts), so that the reference cannot drift from the code: the
// parameter declarations are the one source (name, type, unit, default,
// bounds, doc), as they are for parsing and the HDF5 attributes.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "gouge/component.hpp"
#include "gouge/config.hpp"
#include "gouge/engine.hpp"
#include "gouge/measurement.hpp"
#include "gouge/error.hpp"
#include "gouge/plugin_loader.hpp"
#include "gouge/scene.hpp"
#include "gouge/simulation.hpp"

namespace gouge::cli {
namespace {

std::string quoted(const std::string& s) { return "\"" + json_escape(s) + "\""; }

void params_json(std::ostream& os, const ParamList& params) {
  os << "[";
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ParamDecl& d = params[i];
    os << (i ? ", " : "") << "{\"name\": " << quoted(d.name) << ", \"type\": " << quoted(to_string(d.type))
       << ", \"unit\": " << quoted(d.unit) << ", \"default\": " << (d.deflt ? quoted(*d.deflt) : "null")
       << ", \"optional\": " << (d.optional ? "true" : "false") << ", \"required\": " << (d.required() ? "true" : "false")
       << ", \"bounds\": " << quoted(d.bounds_text()) << ", \"choices\": [";
    for (std::size_t j = 0; j < d.choices.size(); ++j) os << (j ? ", " : "") << quoted(d.choices[j]);
    os << "], \"branchable\": " << (d.branchable ? "true" : "false")
       << ", \"speed_only\": " << (d.speed_only ? "true" : "false") << ", \"doc\": " << quoted(d.doc);
    if (d.sub) {
      os << ", \"sub\": ";
      params_json(os, *d.sub);
    }
    os << "}";
  }
  os << "]";
}

// A value of declaration d that its parsing accepts: 1 in its unit, moved
// inside its bounds; the first choice; a record of placeholders.
ConfigNode placeholder(const ParamDecl& d, bool with_optional);

ConfigNode placeholders(const ParamList& params, bool with_optional) {
  const SourceLoc here{"describe", 0, 0};
  ConfigNode m = ConfigNode::map(here);
  for (const auto& d : params)
    if (d.required() || (with_optional && d.optional)) m.set(d.name, here, placeholder(d, with_optional));
  return m;
}

ConfigNode placeholder(const ParamDecl& d, bool with_optional) {
  const SourceLoc here{"describe", 0, 0};
  double v = 1.0;
  if (d.min && (v < *d.min || (d.min_exclusive && v == *d.min))) v = *d.min + 1.0;
  if (d.max && (v > *d.max || (d.max_exclusive && v == *d.max))) v = d.min ? 0.5 * (*d.min + *d.max) : *d.max - 1.0;
  std::ostringstream num;
  num << v << (d.unit.empty() ? "" : " " + d.unit);
  switch (d.type) {
    case ParamType::Bool: return ConfigNode::scalar("false", here);
    case ParamType::Enum: return ConfigNode::scalar(d.choices.empty() ? "" : d.choices.front(), here);
    case ParamType::Vec2:
    case ParamType::RealList: {
      ConfigNode q = ConfigNode::sequence(here);
      q.push_back(ConfigNode::scalar(num.str(), here));
      if (d.type == ParamType::Vec2) q.push_back(ConfigNode::scalar(num.str(), here));
      return q;
    }
    case ParamType::Section: return placeholders(*d.sub, with_optional);
    case ParamType::Records: {
      ConfigNode q = ConfigNode::sequence(here);
      q.push_back(placeholders(*d.sub, with_optional));
      return q;
    }
    case ParamType::Int: return ConfigNode::scalar(std::to_string(static_cast<long long>(v)), here);
    case ParamType::Real: return ConfigNode::scalar(num.str(), here);
    default: return ConfigNode::scalar("x", here);
  }
}

// The scene a component is built on to describe it: no particles, periodic
// along x, with every group a string parameter names by default (a wall
// controller and the layer measurements need both).
void prepare_scratch(const ComponentSpec& c, Scene& scratch) {
  scratch.cell.period[0] = 1.0;
  for (const auto& d : *c.params)
    if (d.type == ParamType::String && d.deflt && !d.deflt->empty()) scratch.add_group(*d.deflt);
}

}  // namespace

// The engine built as `gouge describe` shows its contract: from the
// component's example if it has one, else from its defaults, with
// placeholder values for the required parameters (a contract depends on
// which options are given, not on their values) and, when the engine needs
// an optional one too (the servo's velocity cap), for the optional ones.
std::unique_ptr<Component> build_for_contract(const ComponentSpec& c, Scene& scratch, std::string& how) {
  const std::string context = "engine '" + c.name + "'";
  prepare_scratch(c, scratch);
  if (!c.example.empty()) {
    how = "example";
    return c.create(parse_params(parse_yaml(c.example, "the example of " + context), *c.params, context, kEngineReservedKeys),
                    scratch);
  }
  std::string why;
  for (bool with_optional : {false, true}) {
    try {
      const ConfigNode given = placeholders(*c.params, with_optional);
      auto obj = c.create(parse_params(given, *c.params, context, kEngineReservedKeys), scratch);
      how = "defaults";
      for (const auto& e : given.entries()) how += (how == "defaults" ? ", placeholders for " : ", ") + e.key;
      return obj;
    } catch (const std::exception& ex) {
      why = ex.what();
    }
  }
  throw Error(why);
}

namespace {

void contract_json(std::ostream& os, const ComponentSpec& c) {
  if (c.kind != ComponentKind::Engine) {
    os << ", \"contract\": null";
    return;
  }
  try {
    Scene scratch;
    std::string how;
    auto obj = build_for_contract(c, scratch, how);
    const auto* e = dynamic_cast<const Engine*>(obj.get());
    if (!e) throw Error("not an engine");
    os << ", \"contract\": [";
    const Contract k = e->contract();
    for (std::size_t i = 0; i < k.size(); ++i)
      os << (i ? ", " : "") << "{\"access\": " << quoted(to_string(k[i].access)) << ", \"resource\": " << quoted(k[i].resource)
         << "}";
    os << "], \"contract_from\": " << quoted(how);
  } catch (const std::exception& ex) {
    os << ", \"contract\": null, \"contract_note\": " << quoted(std::string("not constructible without a scene: ") + ex.what());
  }
}

// A measurement's series, from a measurement built as for a contract (its
// example, or defaults with placeholders) on the scratch scene and set up
// there; null when it needs a scene (columns, particles) to say.
void series_json(std::ostream& os, const ComponentSpec& c) {
  if (c.kind != ComponentKind::Measurement) return;
  try {
    Scene scratch;
    prepare_scratch(c, scratch);
    const ConfigNode given = c.example.empty() ? placeholders(*c.params, false)
                                               : parse_yaml(c.example, "the example of " + c.name);
    auto obj = c.create(parse_params(given, *c.params, "measurement '" + c.name + "'", {"type", "label"}), scratch);
    auto* m = dynamic_cast<Measurement*>(obj.get());
    if (!m) throw Error("not a measurement");
    m->setup(scratch);
    const auto series = m->series();
    os << ", \"series\": [";
    for (std::size_t i = 0; i < series.size(); ++i)
      os << (i ? ", " : "") << "{\"name\": " << quoted(series[i].name) << ", \"unit\": " << quoted(series[i].unit)
         << ", \"doc\": " << quoted(series[i].doc) << "}";
    os << "]";
  } catch (const std::exception& ex) {
    os << ", \"series\": null, \"series_note\": " << quoted(std::string("needs a scene to say: ") + ex.what());
  }
}

void component_json(std::ostream& os, const ComponentSpec& c) {
  os << "{\"kind\": " << quoted(to_string(c.kind)) << ", \"name\": " << quoted(c.name) << ", \"plugin\": " << quoted(c.plugin)
     << ", \"summary\": " << quoted(c.summary) << ", \"example\": " << quoted(c.example) << ", \"params\": ";
  params_json(os, *c.params);
  contract_json(os, c);
  series_json(os, c);
  os << "}";
}

}  // namespace

int cmd_describe_json(const Args& a) {
  const std::string name = a.positional.empty() ? "" : a.positional[0];
  std::ostringstream os;  // printed only when complete: a refusal prints no half document
  bool any = name.empty();
  os << "{\"abi_version\": " << kPluginAbiVersion;
  if (name.empty() || name == "scene") {
    os << ", \"scene\": ";
    params_json(os, scene_params());
    any = true;
  }
  os << ", \"builtin\": [";
  bool first = true;
  for (const auto& c : builtin_components()) {
    if (!name.empty() && c.name != name) continue;
    os << (first ? "" : ", ");
    component_json(os, c);
    first = false;
    any = true;
  }
  os << "], \"plugins\": [";
  PluginManager pm;
  first = true;
  std::string refused_why;
  for (const auto& path : pm.discover()) {
    LoadedPlugin lp;
    try {
      lp = PluginManager::inspect(path);
    } catch (const Error& e) {
      if (!name.empty() && std::filesystem::path(path).filename() == "gouge_" + name + ".so") refused_why = e.what();
      continue;
    }
    const bool whole = name.empty() || lp.name == name;
    bool has = whole;
    for (const auto& c : lp.components) has = has || c.name == name;
    if (!has) continue;
    any = true;
    os << (first ? "" : ", ") << "{\"name\": " << quoted(lp.name) << ", \"version\": " << quoted(lp.version)
       << ", \"abi_version\": " << lp.abi_version << ", \"summary\": " << quoted(lp.summary) << ", \"components\": [";
    first = false;
    bool first_c = true;
    for (const auto& c : lp.components) {
      if (!whole && c.name != name) continue;
      os << (first_c ? "" : ", ");
      component_json(os, c);
      first_c = false;
    }
    os << "]}";
  }
  os << "]}\n";
  if (!any && !refused_why.empty()) throw Error("plugin '" + name + "' was found but refused: " + refused_why);
  if (!any) throw Error("nothing called '" + name + "' in the plugins found (`gouge plugins` lists everything)");
  std::cout << os.str();
  return kOk;
}

}  // namespace gouge::cli
