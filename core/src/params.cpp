#include "gouge/params.hpp"

#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "gouge/units.hpp"

namespace gouge {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Real: return "real";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::String: return "string";
    case ParamType::Enum: return "enum";
    case ParamType::Vec2: return "vec2";
    case ParamType::RealList: return "real list";
    case ParamType::Path: return "path";
    case ParamType::Section: return "section";
    case ParamType::Records: return "list of sections";
    case ParamType::Raw: return "yaml";
  }
  return "?";
}

namespace {
ParamDecl make(std::string name, ParamType t, std::string unit, std::string doc) {
  ParamDecl d;
  d.name = std::move(name);
  d.type = t;
  d.unit = std::move(unit);
  d.doc = std::move(doc);
  if (d.type == ParamType::Real || d.type == ParamType::Vec2 || d.type == ParamType::RealList) {
    try {
      (void)parse_unit(d.unit);  // a bad declared unit is a programming error: fail at registration
    } catch (const Error& e) {
      throw Error("parameter '" + d.name + "' declares a unit gouge cannot read: " + e.what());
    }
  }
  return d;
}
}  // namespace

ParamDecl ParamDecl::real(std::string n, std::string u, std::string doc) {
  return make(std::move(n), ParamType::Real, std::move(u), std::move(doc));
}
ParamDecl ParamDecl::integer(std::string n, std::string doc) { return make(std::move(n), ParamType::Int, "", std::move(doc)); }
ParamDecl ParamDecl::boolean(std::string n, std::string doc) { return make(std::move(n), ParamType::Bool, "", std::move(doc)); }
ParamDecl ParamDecl::string(std::string n, std::string doc) { return make(std::move(n), ParamType::String, "", std::move(doc)); }
ParamDecl ParamDecl::enumeration(std::string n, std::vector<std::string> choices, std::string doc) {
  ParamDecl d = make(std::move(n), ParamType::Enum, "", std::move(doc));
  d.choices = std::move(choices);
  return d;
}
ParamDecl ParamDecl::vec2(std::string n, std::string u, std::string doc) {
  return make(std::move(n), ParamType::Vec2, std::move(u), std::move(doc));
}
ParamDecl ParamDecl::real_list(std::string n, std::string u, std::string doc) {
  return make(std::move(n), ParamType::RealList, std::move(u), std::move(doc));
}
ParamDecl ParamDecl::path(std::string n, std::string doc) { return make(std::move(n), ParamType::Path, "", std::move(doc)); }
ParamDecl ParamDecl::section(std::string n, ParamList sub, std::string doc) {
  ParamDecl d = make(std::move(n), ParamType::Section, "", std::move(doc));
  d.sub = std::make_shared<const ParamList>(std::move(sub));
  return d;
}
ParamDecl ParamDecl::records(std::string n, ParamList sub, std::string doc) {
  ParamDecl d = make(std::move(n), ParamType::Records, "", std::move(doc));
  d.sub = std::make_shared<const ParamList>(std::move(sub));
  return d;
}
ParamDecl ParamDecl::raw(std::string n, std::string doc) { return make(std::move(n), ParamType::Raw, "", std::move(doc)); }

ParamDecl ParamDecl::def(std::string scene_text) && {
  deflt = std::move(scene_text);
  return std::move(*this);
}
ParamDecl ParamDecl::may_branch() && {
  branchable = true;
  return std::move(*this);
}
ParamDecl ParamDecl::speed_setting() && {
  speed_only = true;
  return std::move(*this);
}
ParamDecl ParamDecl::opt() && {
  optional = true;
  return std::move(*this);
}
ParamDecl ParamDecl::bounds(double lo, double hi) && {
  min = lo;
  max = hi;
  return std::move(*this);
}
ParamDecl ParamDecl::at_least(double lo) && {
  min = lo;
  return std::move(*this);
}
ParamDecl ParamDecl::above(double lo) && {
  min = lo;
  min_exclusive = true;
  return std::move(*this);
}
ParamDecl ParamDecl::at_most(double hi) && {
  max = hi;
  return std::move(*this);
}

std::string ParamDecl::bounds_text() const {
  auto num = [&](double v) {
    return unit.empty() ? format_in(v, "") : format_in(v, unit);
  };
  std::string s;
  if (min) s += num(*min) + (min_exclusive ? " < " : " <= ");
  if (min || max) s += name;
  if (max) s += (max_exclusive ? " < " : " <= ") + num(*max);
  return s;
}

// ---------------------------------------------------------------------------

const Params::Value& Params::get(const std::string& name, ParamType t) const {
  for (const auto& [n, v] : values_) {
    if (n != name) continue;
    if (v.decl->type != t)
      throw Error("internal: parameter '" + name + "' of " + context_ + " is " + to_string(v.decl->type) +
                  ", read as " + to_string(t));
    if (!v.present) throw Error("internal: optional parameter '" + name + "' of " + context_ + " read while absent; check has() first");
    return v;
  }
  throw Error("internal: " + context_ + " has no parameter '" + name + "'");
}
double Params::real(const std::string& n) const { return get(n, ParamType::Real).real; }
std::int64_t Params::integer(const std::string& n) const { return get(n, ParamType::Int).integer; }
bool Params::boolean(const std::string& n) const { return get(n, ParamType::Bool).boolean; }
const std::string& Params::str(const std::string& n) const {
  for (const auto& [name, v] : values_)
    if (name == n) {
      ParamType t = v.decl->type;
      if (t == ParamType::String || t == ParamType::Enum || t == ParamType::Path) return get(n, t).text;
    }
  return get(n, ParamType::String).text;
}
std::array<double, 2> Params::vec2(const std::string& n) const {
  const auto& r = get(n, ParamType::Vec2).reals;
  return {r[0], r[1]};
}
const std::vector<double>& Params::reals(const std::string& n) const { return get(n, ParamType::RealList).reals; }
const Params& Params::section(const std::string& n) const { return get(n, ParamType::Section).records.front(); }
const std::vector<Params>& Params::records(const std::string& n) const { return get(n, ParamType::Records).records; }
const ConfigNode& Params::raw(const std::string& n) const { return get(n, ParamType::Raw).raw; }
bool Params::has(const std::string& n) const {
  for (const auto& [name, v] : values_)
    if (name == n) return v.present;
  return false;
}
const SourceLoc& Params::loc(const std::string& n) const {
  for (const auto& [name, v] : values_)
    if (name == n) return v.loc;
  return where_;
}
InputError Params::error(const std::string& name, const std::string& message) const {
  return InputError(loc(name), name, message);
}

std::string Params::format(const Value& v) {
  if (!v.present) return "(absent)";
  const ParamDecl& d = *v.decl;
  switch (d.type) {
    case ParamType::Real: return format_in(v.real, d.unit);
    case ParamType::Int: return std::to_string(v.integer);
    case ParamType::Bool: return v.boolean ? "true" : "false";
    case ParamType::String:
    case ParamType::Enum:
    case ParamType::Path: return v.text;
    case ParamType::Vec2:
    case ParamType::RealList: {
      std::string s = "[";
      for (std::size_t i = 0; i < v.reals.size(); ++i) s += (i ? ", " : "") + format_in(v.reals[i], d.unit);
      return s + "]";
    }
    case ParamType::Section: return "{...}";
    case ParamType::Records: return "[" + std::to_string(v.records.size()) + " items]";
    case ParamType::Raw: return v.raw.to_yaml();
  }
  return "?";
}

std::vector<std::pair<std::string, std::string>> Params::paths() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [name, v] : values_)
    if (v.present && v.decl->type == ParamType::Path) out.emplace_back(name, v.text);
  return out;
}

std::vector<std::string> Params::speed_only_names() const {
  std::vector<std::string> out;
  for (const auto& [name, v] : values_)
    if (v.decl->speed_only) out.push_back(name);
  return out;
}

std::string Params::canonical(bool for_branch, bool skip_defaulted) const {
  std::string out;
  char buf[64];
  for (const auto& [name, v] : values_) {
    if (for_branch && v.decl->branchable) continue;
    if (v.decl->speed_only) continue;
    if (skip_defaulted && v.defaulted) continue;
    out += name + "=";
    if (!v.present) {
      out += "(absent)\n";
      continue;
    }
    switch (v.decl->type) {
      case ParamType::Real:
        std::snprintf(buf, sizeof buf, "%.17g", v.real);
        out += buf;
        break;
      case ParamType::Int: out += std::to_string(v.integer); break;
      case ParamType::Bool: out += v.boolean ? "true" : "false"; break;
      case ParamType::String:
      case ParamType::Enum: out += v.text; break;
      // The file, not its spelling: "scenes/x.txt" from the repository root
      // and "/abs/scenes/x.txt" are the same packing (a run resumed or
      // branched from another working directory, or by a sweep).
      case ParamType::Path: out += std::filesystem::absolute(v.text).lexically_normal().string(); break;
      case ParamType::Vec2:
      case ParamType::RealList:
        for (double r : v.reals) {
          std::snprintf(buf, sizeof buf, "%.17g,", r);
          out += buf;
        }
        break;
      case ParamType::Section:
      case ParamType::Records:
        out += "{\n";
        for (const auto& rec : v.records) out += rec.canonical(for_branch, skip_defaulted) + ";\n";
        out += "}";
        break;
      case ParamType::Raw: out += v.raw.to_yaml(); break;
    }
    out += "\n";
  }
  return out;
}

// ---------------------------------------------------------------------------
namespace {

void check_bounds(const ParamDecl& d, double v, const SourceLoc& loc, const std::string& shown) {
  bool bad = (d.min && (d.min_exclusive ? !(v > *d.min) : !(v >= *d.min))) ||
             (d.max && (d.max_exclusive ? !(v < *d.max) : !(v <= *d.max)));
  if (bad) throw InputError(loc, d.name, "'" + shown + "' is out of bounds: expected " + d.bounds_text());
}

double parse_real_node(const ParamDecl& d, const ConfigNode& n) {
  if (!n.is_scalar())
    throw InputError(n.loc(), d.name, "expected a quantity in " + (d.unit.empty() ? std::string("1") : d.unit) +
                                          ", got " + n.kind_name());
  double v;
  try {
    v = parse_quantity_as(n.text(), d.unit);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(n.loc(), d.name, e.what());
  }
  check_bounds(d, v, n.loc(), n.text());
  return v;
}

void fill(Params::Value& out, const ParamDecl& d, const ConfigNode& n, const std::string& context);

Params parse_sub(const ConfigNode& n, const ParamDecl& d, const std::string& context) {
  if (!n.is_map()) throw InputError(n.loc(), d.name, "expected a mapping of keys, got " + std::string(n.kind_name()));
  return parse_params(n, *d.sub, context + "." + d.name);
}

void fill(Params::Value& out, const ParamDecl& d, const ConfigNode& n, const std::string& context) {
  out.loc = n.loc();
  out.present = true;
  auto need_scalar = [&](const char* what) {
    if (!n.is_scalar()) throw InputError(n.loc(), d.name, std::string("expected ") + what + ", got " + n.kind_name());
  };
  switch (d.type) {
    case ParamType::Real: out.real = parse_real_node(d, n); break;
    case ParamType::Int: {
      need_scalar("an integer");
      const std::string& t = n.text();
      char* end = nullptr;
      errno = 0;
      long long v = std::strtoll(t.c_str(), &end, 10);
      if (errno == ERANGE) throw InputError(n.loc(), d.name, "'" + t + "' is out of the 64-bit integer range");
      if (t.empty() || *end != 0) {
        // Accept integral floating forms such as 1e6.
        double dv = std::strtod(t.c_str(), &end);
        bool hex = t.find_first_of("xX") != std::string::npos;
        if (t.empty() || *end != 0 || hex || !std::isfinite(dv) || dv != std::floor(dv) || std::fabs(dv) > 9e18)
          throw InputError(n.loc(), d.name, "'" + t + "' is not an integer");
        v = static_cast<long long>(dv);
      }
      check_bounds(d, static_cast<double>(v), n.loc(), t);
      out.integer = v;
      break;
    }
    case ParamType::Bool: {
      need_scalar("true or false");
      const std::string& t = n.text();
      std::string lower;
      for (char ch : t) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (lower == "true" || lower == "yes" || lower == "on") out.boolean = true;
      else if (lower == "false" || lower == "no" || lower == "off") out.boolean = false;
      else throw InputError(n.loc(), d.name, "'" + t + "' is not true or false");
      break;
    }
    case ParamType::String: need_scalar("text"); out.text = n.text(); break;
    case ParamType::Enum: {
      need_scalar("one of the choices");
      bool ok = false;
      for (const auto& c : d.choices) ok = ok || c == n.text();
      if (!ok) {
        std::string list;
        for (const auto& c : d.choices) list += (list.empty() ? "" : ", ") + c;
        std::string near = nearest(n.text(), d.choices);
        throw InputError(n.loc(), d.name, "'" + n.text() + "' is not one of: " + list +
                                              (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      out.text = n.text();
      break;
    }
    case ParamType::Path: {
      need_scalar("a file name");
      std::filesystem::path p(n.text());
      if (p.is_relative() && !n.loc().file.empty() && n.loc().line > 0)
        p = std::filesystem::path(n.loc().file).parent_path() / p;
      out.text = p.lexically_normal().string();
      break;
    }
    case ParamType::Vec2:
    case ParamType::RealList: {
      if (!n.is_sequence())
        throw InputError(n.loc(), d.name, std::string("expected a list like ") +
                                              (d.unit.empty() ? "[1, 2]" : "[1 " + d.unit + ", 2 " + d.unit + "]") +
                                              ", got " + n.kind_name());
      if (d.type == ParamType::Vec2 && n.items().size() != 2)
        throw InputError(n.loc(), d.name, "expected 2 components [x, y], got " + std::to_string(n.items().size()));
      for (const auto& item : n.items()) out.reals.push_back(parse_real_node(d, item));
      break;
    }
    case ParamType::Section: out.records.push_back(parse_sub(n, d, context)); break;
    case ParamType::Records: {
      if (!n.is_sequence()) throw InputError(n.loc(), d.name, "expected a list, got " + std::string(n.kind_name()));
      for (const auto& item : n.items()) out.records.push_back(parse_sub(item, d, context));
      break;
    }
    case ParamType::Raw: out.raw = n; break;
  }
}

}  // namespace

Params parse_params(const ConfigNode& map, const ParamList& decls, const std::string& context,
                    const std::vector<std::string>& reserved) {
  Params p;
  p.where_ = map.loc();
  p.context_ = context;
  if (!map.is_map() && !map.is_null())
    throw InputError(map.loc(), "", context + ": expected a mapping of keys, got " + map.kind_name());
  // Unknown keys first: a misspelling is the likeliest mistake.
  if (map.is_map()) {
    for (const auto& e : map.entries()) {
      bool known = false;
      for (const auto& d : decls) known = known || d.name == e.key;
      for (const auto& r : reserved) known = known || r == e.key;
      if (known) continue;
      std::vector<std::string> names;
      for (const auto& d : decls) names.push_back(d.name);
      std::string near = nearest(e.key, names);
      std::string msg = "unknown key in " + context;
      if (!near.empty()) msg += "; did you mean '" + near + "'?";
      else {
        msg += "; valid keys:";
        for (const auto& nm : names) msg += " " + nm;
      }
      throw InputError(e.key_loc, e.key, msg);
    }
  }
  for (const auto& d : decls) {
    Params::Value v;
    v.decl = &d;
    const ConfigNode::Entry* e = map.is_map() ? map.find_entry(d.name) : nullptr;
    if (e) {
      fill(v, d, e->value, context);
    } else if (d.deflt) {
      // Text defaults are taken verbatim; others are scene text ("9 mm", "[0 N, 0 N]").
      SourceLoc dl{"default of " + context + "." + d.name, 0, 0};
      bool text = d.type == ParamType::String || d.type == ParamType::Path || d.type == ParamType::Enum;
      ConfigNode dn = text ? ConfigNode::scalar(*d.deflt, dl) : parse_yaml(*d.deflt, dl.file);
      if (dn.is_null()) dn = ConfigNode::scalar("", dl);
      fill(v, d, dn, context);
      v.loc = SourceLoc{"default of " + context + "." + d.name, 0, 0};
      v.defaulted = true;
    } else if (!d.optional) {
      throw InputError(map.loc(), d.name, "missing required key in " + context + " (" + d.doc + ")");
    }
    p.values_.emplace_back(d.name, std::move(v));
  }
  return p;
}

}  // namespace gouge
