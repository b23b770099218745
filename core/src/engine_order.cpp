// Checks an engine list against the engines' declared contracts.
#include <algorithm>

#include "gouge/engine.hpp"

namespace gouge {

namespace res {
bool is_core(const std::string& r) {
  return r == position || r == velocity || r == force || r == mass || r == contacts || r == cell;
}
}  // namespace res

const char* to_string(Access a) {
  switch (a) {
    case Access::Read: return "reads";
    case Access::ReadOptional: return "reads if present";
    case Access::ReadFinal: return "needs the final value of";
    case Access::Reset: return "resets";
    case Access::Accumulate: return "adds to";
    case Access::Write: return "writes";
    case Access::Provide: return "provides";
  }
  return "?";
}

namespace {

std::string who(const EngineSlot& e) {
  return e.label == e.type ? "engine '" + e.label + "'" : "engine '" + e.label + "' (" + e.type + ")";
}

bool modifies(Access a) {
  return a == Access::Reset || a == Access::Accumulate || a == Access::Write || a == Access::Provide;
}
bool writes(Access a) { return a == Access::Write || a == Access::Provide; }
bool reads(Access a) { return a == Access::Read || a == Access::ReadOptional || a == Access::ReadFinal; }

}  // namespace

void validate_engine_order(const std::vector<EngineSlot>& engines) {
  struct Use {
    std::size_t engine;
    Access access;
  };
  // Per resource, its uses in list order. Dead engines do not run, so they do
  // not count.
  std::vector<std::pair<std::string, std::vector<Use>>> by_res;
  auto uses_of = [&](const std::string& r) -> std::vector<Use>& {
    for (auto& [name, u] : by_res)
      if (name == r) return u;
    by_res.emplace_back(r, std::vector<Use>{});
    return by_res.back().second;
  };
  for (std::size_t i = 0; i < engines.size(); ++i) {
    if (engines[i].dead || !engines[i].engine) continue;
    for (const auto& u : engines[i].engine->contract()) uses_of(u.resource).push_back(Use{i, u.access});
  }

  for (const auto& [resource, uses] : by_res) {
    // 0. A reset that skips steps lets the accumulations of the steps in
    //    between pile up.
    for (const auto& u : uses) {
      const EngineSlot& e = engines[u.engine];
      if (u.access == Access::Reset && e.every != 1)
        throw InputError(e.loc, e.label,
                         who(e) + " resets " + resource + " only every " + std::to_string(e.every) +
                             " steps, so what is added to it in the other steps would pile up; it must run every step");
    }
    // 1. Accumulate needs a Reset earlier in the same step.
    for (std::size_t k = 0; k < uses.size(); ++k) {
      if (uses[k].access != Access::Accumulate) continue;
      bool reset_before = std::any_of(uses.begin(), uses.begin() + k, [](const Use& u) { return u.access == Access::Reset; });
      if (!reset_before) {
        const EngineSlot& e = engines[uses[k].engine];
        auto resetter = std::find_if(uses.begin() + k, uses.end(), [](const Use& u) { return u.access == Access::Reset; });
        std::string hint = resetter != uses.end()
                               ? "; " + who(engines[resetter->engine]) + " resets it but comes after: move it before " + who(e)
                               : "; add an engine that resets it (e.g. force_resetter) before " + who(e);
        throw InputError(e.loc, e.label, who(e) + " adds to " + resource + ", but nothing resets " + resource + " before it in the step" + hint);
      }
    }
    // 2. ReadFinal: nothing may modify the resource after the reader.
    for (std::size_t k = 0; k < uses.size(); ++k) {
      if (uses[k].access != Access::ReadFinal) continue;
      for (std::size_t j = k + 1; j < uses.size(); ++j) {
        if (!modifies(uses[j].access)) continue;
        const EngineSlot& reader = engines[uses[k].engine];
        const EngineSlot& late = engines[uses[j].engine];
        throw InputError(late.loc, late.label,
                         who(reader) + " needs the final " + resource + " of the step, but " + who(late) + " " +
                             to_string(uses[j].access) + " " + resource + " after it: move " + who(late) + " before " +
                             who(reader));
      }
    }
    // 3. A Reset must not discard contributions nobody has read yet.
    for (std::size_t k = 0; k < uses.size(); ++k) {
      if (uses[k].access != Access::Reset) continue;
      for (std::size_t j = k; j-- > 0;) {
        Access a = uses[j].access;
        if (reads(a) || a == Access::Reset) break;
        if (a == Access::Accumulate || writes(a)) {
          const EngineSlot& lost = engines[uses[j].engine];
          const EngineSlot& resetter = engines[uses[k].engine];
          throw InputError(resetter.loc, resetter.label,
                           who(resetter) + " resets " + resource + " right after " + who(lost) + " " + to_string(a) +
                               " it, before anything reads it: the contribution is lost. Move " + who(resetter) +
                               " earlier");
        }
      }
    }
    // 4b. A Write where others add: the writer would throw away what was
    //     added before it, or what it wrote would be added to as if it were
    //     a sum. Declare Accumulate (after a Reset) instead.
    {
      auto acc = std::find_if(uses.begin(), uses.end(), [](const Use& u) { return u.access == Access::Accumulate; });
      auto wr = std::find_if(uses.begin(), uses.end(), [](const Use& u) { return writes(u.access); });
      if (acc != uses.end() && wr != uses.end()) {
        const EngineSlot& w = engines[wr->engine];
        const EngineSlot& a = engines[acc->engine];
        throw InputError(w.loc, w.label,
                         who(w) + " writes " + resource + ", which " + who(a) +
                             " adds to: a write would discard the sum. An engine that contributes to " + resource +
                             " declares Accumulate (and one engine Resets it first)");
      }
    }
    // 6. What an engine provides for others must be read by one, or the
    //    engine has no effect (healing's µ in a scene whose law ignores µ).
    for (const auto& u : uses) {
      if (u.access != Access::Provide) continue;
      const bool read = std::any_of(uses.begin(), uses.end(),
                                    [&](const Use& r) { return r.engine != u.engine && reads(r.access); });
      if (!read) {
        const EngineSlot& e = engines[u.engine];
        throw InputError(e.loc, e.label,
                         who(e) + " provides " + resource + " for other engines, but no engine of this scene reads " +
                             resource + ", so it would have no effect; add an engine that uses it (e.g. the contact "
                             "law cundall_strack reads contact.mu) or remove " + who(e));
      }
    }
    // 4. A plugin resource read by someone must be produced by someone.
    if (!res::is_core(resource)) {
      bool produced = std::any_of(uses.begin(), uses.end(), [](const Use& u) { return modifies(u.access); });
      bool required = std::any_of(uses.begin(), uses.end(), [](const Use& u) { return u.access != Access::ReadOptional; });
      if (!produced && required) {
        auto first = std::find_if(uses.begin(), uses.end(), [](const Use& u) { return u.access != Access::ReadOptional; });
        const EngineSlot& e = engines[first->engine];
        throw InputError(e.loc, e.label,
                         who(e) + " " + to_string(first->access) + " " + resource +
                             ", which no engine of this scene produces; add the engine that provides it");
      }
    }
  }
}

std::vector<std::string> engines_without_effect(const std::vector<EngineSlot>& engines) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < engines.size(); ++i) {
    if (engines[i].dead) continue;
    std::vector<std::string> written;
    bool effect = false;
    for (const auto& u : engines[i].engine->contract()) {
      if (!modifies(u.access)) continue;
      if (res::is_core(u.resource)) effect = true;
      written.push_back(u.resource);
      for (std::size_t j = 0; j < engines.size() && !effect; ++j) {
        if (j == i || engines[j].dead) continue;
        for (const auto& r : engines[j].engine->contract())
          if (r.resource == u.resource && reads(r.access)) effect = true;
      }
    }
    if (effect || written.empty()) continue;
    std::string list;
    for (std::size_t k = 0; k < written.size(); ++k) list += (k ? ", " : "") + written[k];
    out.push_back(who(engines[i]) + " has no effect on the simulation: no other engine reads what it writes (" + list +
                  "); a measurement or writer may, or the engine that would use it is missing");
  }
  return out;
}

void note_force_users(std::vector<EngineSlot>& engines) {
  for (auto& e : engines) {
    e.touches_force = false;
    if (!e.engine) continue;
    for (const auto& u : e.engine->contract())
      if (u.resource == res::force && u.access != Access::Reset) e.touches_force = true;
    e.starts_force_sums = e.engine->starts_force_sums();
  }
}

}  // namespace gouge
