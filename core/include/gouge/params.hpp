// One declaration per parameter: name, type, default, unit, bounds, doc.
// The same list drives scene parsing and validation, the HDF5 attributes of a
// run, and `gouge describe`. Components declare theirs as a static list:
//
//   static const ParamList& params() {
//     static const ParamList p = {
//         Param::real("damping", "1", "Cundall local damping coefficient").def("0").bounds(0, 1),
//         Param::real("gravity", "m/s^2", "gravity along y").def("-9.81 m/s^2"),
//     };
//     return p;
//   }
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gouge/config.hpp"
#include "gouge/error.hpp"

namespace gouge {

enum class ParamType {
  Real,      // a quantity, converted to SI; `unit` says which dimension it must have
  Int,       // an integer (64-bit)
  Bool,      // true/false
  String,    // free text
  Enum,      // one of `choices`
  Vec2,      // [x, y], each a quantity in `unit`
  RealList,  // [a, b, ...], each a quantity in `unit`
  Path,      // a file name, resolved relative to the scene file that wrote it
  Section,   // a mapping parsed against `sub`
  Records,   // a list of mappings, each parsed against `sub`
  Raw,       // any YAML, validated by the component itself (keeps locations)
};
const char* to_string(ParamType t);

struct ParamDecl;
using ParamList = std::vector<ParamDecl>;

struct ParamDecl {
  std::string name;
  ParamType type = ParamType::Real;
  std::string unit;                  // for Real/Vec2/RealList: e.g. "m/s"; "" = dimensionless
  std::optional<std::string> deflt;  // default as scene text; nullopt = required (unless optional)
  bool optional = false;             // may be absent, with no default
  std::optional<double> min, max;    // bounds on SI value (Real, Int, each element of lists)
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;  // Enum
  std::shared_ptr<const ParamList> sub;  // Section, Records
  std::string doc;
  // May differ when a run branches from another run's state (`gouge run
  // --from`): it sets what happens next (a velocity program, a healing law),
  // not what the state is (particles, stiffness, dt).
  bool branchable = false;
  // Changes how fast a run goes, never what it computes (the same bits,
  // which the component's tests show): left out of the checkpoint's
  // scene_state, so a run may resume or branch with another value.
  bool speed_only = false;

  // Builders ------------------------------------------------------------
  static ParamDecl real(std::string name, std::string unit, std::string doc);
  static ParamDecl integer(std::string name, std::string doc);
  static ParamDecl boolean(std::string name, std::string doc);
  static ParamDecl string(std::string name, std::string doc);
  static ParamDecl enumeration(std::string name, std::vector<std::string> choices, std::string doc);
  static ParamDecl vec2(std::string name, std::string unit, std::string doc);
  static ParamDecl real_list(std::string name, std::string unit, std::string doc);
  static ParamDecl path(std::string name, std::string doc);
  static ParamDecl section(std::string name, ParamList sub, std::string doc);
  static ParamDecl records(std::string name, ParamList sub, std::string doc);
  static ParamDecl raw(std::string name, std::string doc);

  ParamDecl def(std::string scene_text) &&;
  ParamDecl opt() &&;
  ParamDecl bounds(double lo, double hi) &&;  // lo <= v <= hi
  ParamDecl at_least(double lo) &&;           // v >= lo
  ParamDecl above(double lo) &&;              // v > lo
  ParamDecl at_most(double hi) &&;            // v <= hi
  ParamDecl may_branch() &&;                  // sets `branchable`
  ParamDecl speed_setting() &&;               // sets `speed_only`

  bool required() const { return !deflt && !optional; }
  std::string bounds_text() const;  // e.g. "0 <= v <= 1", "" when unbounded
};
using Param = ParamDecl;

// Resolved values, in declaration order. Lookups here are by name, so do them
// when a component is built, never in a per-particle or per-contact loop.
class Params {
 public:
  // Declared here, defaulted after the class: Value holds a vector of
  // Params, and clang (14) with C++20's constexpr std::vector instantiates
  // its destructor while Params is still incomplete.
  Params();
  ~Params();
  Params(const Params&);
  Params(Params&&) noexcept;
  Params& operator=(const Params&);
  Params& operator=(Params&&) noexcept;

  struct Value {
    const ParamDecl* decl = nullptr;
    bool present = false;    // false only for an absent optional parameter
    bool defaulted = false;  // took the declared default
    SourceLoc loc;
    double real = 0;
    std::int64_t integer = 0;
    bool boolean = false;
    std::string text;  // String, Enum, Path (resolved)
    std::vector<double> reals;  // Vec2 (size 2), RealList
    std::vector<Params> records;  // Section (size 1), Records
    ConfigNode raw;
  };

  double real(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& str(const std::string& name) const;  // String, Enum, Path
  std::array<double, 2> vec2(const std::string& name) const;
  const std::vector<double>& reals(const std::string& name) const;
  const Params& section(const std::string& name) const;
  const std::vector<Params>& records(const std::string& name) const;
  const ConfigNode& raw(const std::string& name) const;
  bool has(const std::string& name) const;  // present (given or defaulted)
  // The present Path-type parameters (files a component reads): name, value.
  std::vector<std::pair<std::string, std::string>> paths() const;
  const SourceLoc& loc(const std::string& name) const;
  const SourceLoc& where() const { return where_; }  // the mapping itself
  const std::string& context() const { return context_; }
  // The label of the component these parameters belong to (engines,
  // measurements, ...): name your published quantities "<label>.<name>".
  const std::string& label() const { return label_; }
  void set_label(std::string l) { label_ = std::move(l); }

  const std::vector<std::pair<std::string, Value>>& values() const { return values_; }

  // An InputError pointing at parameter `name` (for checks a component makes
  // across parameters, e.g. "r_min must be below r_max").
  InputError error(const std::string& name, const std::string& message) const;

  // Human/YAML text of a value in its declared unit ("9 mm").
  static std::string format(const Value& v);
  // Every value in SI at full precision, one "name=value" per line, so two
  // parameter sets compare equal exactly when they mean the same ("1 ms" and
  // "0.001 s" agree).
  // `for_branch`: leave out the branchable parameters (what a branched run
  // may change). `skip_defaulted`: leave out the parameters that took their
  // declared default (a checkpoint written before a parameter existed lacks
  // its line; see read_checkpoint).
  std::string canonical(bool for_branch = false, bool skip_defaulted = false) const;
  // The speed settings' names (canonical() leaves them out).
  std::vector<std::string> speed_only_names() const;

 private:
  friend Params parse_params(const ConfigNode&, const ParamList&, const std::string&,
                             const std::vector<std::string>&);
  const Value& get(const std::string& name, ParamType t) const;
  std::vector<std::pair<std::string, Value>> values_;
  SourceLoc where_;
  std::string context_;
  std::string label_;
};

inline Params::Params() = default;
inline Params::~Params() = default;
inline Params::Params(const Params&) = default;
inline Params::Params(Params&&) noexcept = default;
inline Params& Params::operator=(const Params&) = default;
inline Params& Params::operator=(Params&&) noexcept = default;

// Parses a mapping against declarations. Unknown keys are errors with a
// "did you mean" suggestion; wrong types, units and bounds say what was
// expected; missing required keys are named. `reserved` keys (e.g. "type",
// "label") are allowed and skipped. `context` names the owner in messages
// ("engine 'newton'").
Params parse_params(const ConfigNode& map, const ParamList& decls, const std::string& context,
                    const std::vector<std::string>& reserved = {});

}  // namespace gouge
