#include "gouge/contract_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <variant>

#include "gouge/checkpoint.hpp"
#include "gouge/engine.hpp"

namespace gouge {

std::string resource_of(const Table& t, const std::string& c) {
  if (t.name() == "particles") {
    if (c == "x" || c == "y" || c == "theta") return res::position;
    if (c == "vx" || c == "vy" || c == "omega") return res::velocity;
    if (c == "fx" || c == "fy" || c == "torque") return res::force;
    if (c == "radius" || c == "mass" || c == "inertia") return res::mass;
    if (c == "uid") return "particle.order";
    if (c == "group" || c == "dofs") return "particle.dofs";
    return "particle." + c;
  }
  if (c == "id1" || c == "id2" || c == "shift_x" || c == "shift_y") return res::contacts;
  if (c == "real") return "contact.state";
  if (c == "nx" || c == "ny" || c == "fn" || c == "fs_x" || c == "fs_y" || c == "f_x" || c == "f_y" || c == "torque1" ||
      c == "torque2")
    return "contact.force";
  if (c == "kn" || c == "ks") return "contact.stiffness";
  if (c == "slip") return "contact.slip";
  return "contact." + c;
}

namespace {

// FNV-1a over the bytes of a column, rows taken in `order` (empty: as stored).
std::uint64_t hash_column(const Table::Storage& st, const std::vector<std::int32_t>& order) {
  std::uint64_t h = 1469598103934665603ull;
  auto eat = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  std::visit(
      [&](const auto& v) {
        if (order.empty())
          for (const auto& x : v) eat(&x, sizeof x);
        else
          for (std::int32_t r : order) eat(&v[static_cast<std::size_t>(r)], sizeof v[0]);
      },
      st);
  return h;
}

// A hash per (resource, what) of the state an engine may change.
using Hashes = std::map<std::pair<std::string, std::string>, std::uint64_t>;

Hashes hash_state(const Scene& s) {
  Hashes out;
  // Particle columns in uid order, so that a reordering of the rows (the
  // collider's) changes only particle.order, the uid column as stored.
  const std::vector<std::int32_t> by_uid = s.rows_by_uid();
  for (std::size_t i = 0; i < s.particles.column_count(); ++i) {
    const std::string& n = s.particles.spec(i).name;
    const bool order = n == "uid";
    out[{resource_of(s.particles, n), "column " + n + " of particles"}] =
        hash_column(s.particles.storage(i), order ? std::vector<std::int32_t>{} : by_uid);
  }
  for (std::size_t i = 0; i < s.contacts.column_count(); ++i) {
    const std::string& n = s.contacts.spec(i).name;
    out[{resource_of(s.contacts, n), "column " + n + " of contacts"}] = hash_column(s.contacts.storage(i), {});
  }
  out[{res::contacts, "the number of contacts"}] = s.contacts.size();
  Column<double> pos, force;
  for (const auto& w : s.flat_walls) {
    pos.insert(pos.end(), {w.point[0], w.point[1]});
    force.insert(force.end(), {w.force[0], w.force[1]});
  }
  out[{"flat_wall.position", "the flat walls' positions"}] = hash_column(Table::Storage{pos}, {});
  out[{"flat_wall.force", "the flat walls' forces"}] = hash_column(Table::Storage{force}, {});
  out[{res::cell, "the periodic cell"}] =
      hash_column(Table::Storage{Column<double>{s.cell.period[0], s.cell.period[1]}}, {});
  return out;
}

bool modifies(Access a) {
  return a == Access::Reset || a == Access::Accumulate || a == Access::Write || a == Access::Provide;
}

// True if contact column `name` changed only in rows whose contact opened
// this step (real went from non-zero to 0), each to the column's initial
// value: the history reset of erase_opened.
bool only_opened_rows_changed(const Table& before, const Table& after, const std::string& name) {
  const std::size_t i = after.index_of(name), r = after.index_of("real");
  if (i == Table::npos || r == Table::npos || before.size() != after.size() || before.index_of(name) != i) return false;
  const auto& real0 = std::get<Column<std::int8_t>>(before.storage(r));
  const auto& real1 = std::get<Column<std::int8_t>>(after.storage(r));
  const double init = after.spec(i).initial;
  bool ok = true;
  std::visit(
      [&](const auto& v1) {
        using V = std::decay_t<decltype(v1)>;
        const V& v0 = std::get<V>(before.storage(i));
        for (std::size_t k = 0; k < v1.size() && ok; ++k) {
          if (std::memcmp(&v0[k], &v1[k], sizeof v1[k]) == 0) continue;
          const auto reset_value = static_cast<typename V::value_type>(init);
          ok = real0[k] != 0 && real1[k] == 0 && std::memcmp(&v1[k], &reset_value, sizeof v1[k]) == 0;
        }
      },
      after.storage(i));
  return ok;
}

// "column mu of contacts" -> "mu"
std::string column_name(const std::string& what) {
  const std::size_t a = what.find(' '), b = what.rfind(" of ");
  return what.substr(a + 1, b - a - 1);
}

// ---- undeclared reads ----------------------------------------------------
// A read changes nothing a hash can see, so it is found by its effect: the
// engine runs again from the same state (the scene copied, the engine's own
// state through save_state/load_state) with one resource it does not
// declare nudged, and whatever it produces is compared with its real step.
// Columns that are structure rather than state (the pairs' ids and images,
// uid, group, dofs) are never nudged.

bool structural(const Table& t, const std::string& c) {
  if (t.name() == "particles") return c == "uid" || c == "group" || c == "dofs";
  return c == "id1" || c == "id2" || c == "shift_x" || c == "shift_y";
}

// The resources a nudge can probe: every non-structural column's, and the
// flat walls'.
std::set<std::string> probed_resources(const Scene& s) {
  std::set<std::string> out;
  for (const Table* t : {&s.particles, &s.contacts})
    for (std::size_t i = 0; i < t->column_count(); ++i)
      if (!structural(*t, t->spec(i).name)) out.insert(resource_of(*t, t->spec(i).name));
  if (!s.flat_walls.empty()) out.insert({"flat_wall.position", "flat_wall.force"});
  return out;
}

// Changes every value of resource r: a real by 1e-9 of the column's largest
// magnitude (1e-12 if it is all zero), a column of 0/1 flags by flipping it;
// other integer columns are left alone. Returns false if nothing changed.
bool nudge(Scene& s, const std::string& r) {
  bool any = false;
  for (Table* t : {&s.particles, &s.contacts})
    for (std::size_t i = 0; i < t->column_count(); ++i) {
      const std::string& name = t->spec(i).name;
      if (structural(*t, name) || resource_of(*t, name) != r) continue;
      std::visit(
          [&](auto& v) {
            using T = typename std::decay_t<decltype(v)>::value_type;
            if (v.empty()) return;
            if constexpr (std::is_floating_point_v<T>) {
              double scale = 0;
              for (const T x : v) scale = std::max(scale, std::fabs(static_cast<double>(x)));
              const T d = static_cast<T>(scale > 0 ? 1e-9 * scale : 1e-12);
              for (T& x : v) x += d;
              any = true;
            } else {
              for (const T x : v)
                if (x != 0 && x != 1) return;
              for (T& x : v) x = static_cast<T>(1 - x);
              any = true;
            }
          },
          t->storage(i));
    }
  for (auto& w : s.flat_walls) {
    double* v = r == "flat_wall.position" ? w.point : (r == "flat_wall.force" ? w.force : nullptr);
    if (!v) continue;
    v[0] += 1e-12 + 1e-9 * std::fabs(v[0]);
    v[1] += 1e-12 + 1e-9 * std::fabs(v[1]);
    any = true;
  }
  return any;
}

// The state's hashes, and the published quantities' values (an engine's
// results may be a quantity only).
Hashes hash_results(const Scene& s) {
  Hashes h = hash_state(s);
  Column<double> q;
  for (const auto& x : s.quantities) q.push_back(x.value);
  h[{"quantities", "the published quantities"}] = hash_column(Table::Storage{q}, {});
  return h;
}

// The resources whose nudge changes what engine e produces from state s0
// (e's own state st0), against `real` (its results unnudged), other than the
// nudged resource's own columns. The scene is left as e left it after the
// last probe.
std::vector<std::pair<std::string, std::string>> undeclared_reads(Scene& s, const Scene& s0, Engine& e,
                                                                   const StateStore& st0, const Hashes& real,
                                                                   const std::set<std::string>& declared) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& r : probed_resources(s0)) {
    if (declared.count(r)) continue;
    s = s0;
    e.load_state(st0);
    if (!nudge(s, r)) continue;
    std::string changed;
    try {
      e.step(s);
      const Hashes h = hash_results(s);
      for (const auto& [key, value] : real) {
        if (key.first == r) continue;
        const auto it = h.find(key);
        if (it == h.end() || it->second != value) {
          changed = key.second;
          break;
        }
      }
    } catch (const std::exception& ex) {
      changed = std::string("whether it throws (") + ex.what() + ")";
    }
    if (!changed.empty()) out.emplace_back(r, changed);
  }
  return out;
}

}  // namespace

std::vector<ContractViolation> check_contracts(Simulation& sim, std::int64_t steps, bool reads) {
  std::vector<ContractViolation> out;
  std::set<std::pair<std::string, std::string>> reported;  // (engine, resource)
  Scene& s = sim.scene;
  // The state's hashes after the last engine that ran: the next engine's
  // "before" (an engine that does not run this step changes nothing).
  Hashes current = hash_state(s);
  for (std::int64_t n = 0; n < steps && !sim.finished(); ++n) {
    for (auto& e : sim.engines) {
      if (e.dead || s.step % e.every != 0) continue;
      std::set<std::string> may;
      for (const auto& u : e.engine->contract())
        if (modifies(u.access)) may.insert(u.resource);
      const bool rebuilds = may.count(res::contacts) > 0;
      // A contact that opens forgets its history (gouge/contact/columns.hpp,
      // erase_opened): whoever writes contact.state resets the checkpointed
      // contact columns of the rows that opened, plugin columns included.
      const bool opens = may.count("contact.state") > 0;
      // The core's zeroing of the forces before e (a deferred reset) is not
      // e's doing.
      if (settle_force_reset(s, e)) current = hash_state(s);
      const Hashes before = std::move(current);
      std::optional<Table> contacts_before;
      if (opens) contacts_before = s.contacts;
      // The real step from a saved state, then the probes for undeclared
      // reads from the same state, then the real step's state again.
      const Scene s0 = s;
      StateStore st0;
      e.engine->save_state(st0);
      e.engine->step(s);
      current = hash_state(s);
      const Hashes& after = current;
      if (reads) {
        std::set<std::string> declared;
        for (const auto& u : e.engine->contract()) declared.insert(u.resource);
        const Hashes real = hash_results(s);
        const Scene s1 = s;
        StateStore st1;
        e.engine->save_state(st1);
        for (const auto& [resource, what] : undeclared_reads(s, s0, *e.engine, st0, real, declared))
          if (reported.insert({e.label + " reads", resource}).second)
            out.push_back({s0.step, e.label, resource, what, true});
        s = s1;
        e.engine->load_state(st1);
      }
      for (const auto& [key, h] : after) {
        const auto it = before.find(key);
        if (it != before.end() && it->second == h) continue;
        const std::string& resource = key.first;
        if (may.count(resource)) continue;
        // A rebuild of the contact list moves every contact column.
        if (rebuilds && key.second.find(" of contacts") != std::string::npos) continue;
        if (opens && key.second.find(" of contacts") != std::string::npos && resource.rfind("contact.", 0) == 0 &&
            only_opened_rows_changed(*contacts_before, s.contacts, column_name(key.second)))
          continue;
        if (!reported.insert({e.label, resource}).second) continue;
        out.push_back({s.step, e.label, resource, key.second, false});
      }
    }
    if (s.force_reset_pending) {  // as Simulation::step
      s.zero_forces();
      current = hash_state(s);
    }
    s.time += s.dt;
    s.step += 1;
  }
  return out;
}

}  // namespace gouge
