#include "gouge/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "gouge/error.hpp"
#include "gouge/h5.hpp"
#include "gouge/version.hpp"

namespace gouge {

const std::vector<double>& StateStore::real(const std::string& key) const {
  auto it = real_.find(key);
  if (it == real_.end()) throw Error("checkpoint has no engine state '" + key + "'");
  return it->second;
}
const std::vector<std::int64_t>& StateStore::ints(const std::string& key) const {
  auto it = ints_.find(key);
  if (it == ints_.end()) throw Error("checkpoint has no engine state '" + key + "'");
  return it->second;
}

namespace {

void write_table(hid_t parent, const Table& t) {
  h5::Id g = h5::create_group(parent, t.name());
  h5::attr(g, "rows", static_cast<std::int64_t>(t.size()));
  for (std::size_t i = 0; i < t.column_count(); ++i) {
    const ColumnSpec& s = t.spec(i);
    if (!s.checkpointed) continue;
    std::visit([&](const auto& v) { h5::write_array(g, s.name, v); }, t.storage(i));
    h5::Id d(H5Dopen2(g, s.name.c_str(), H5P_DEFAULT), H5Dclose);
    h5::attr(d, "unit", s.unit);
  }
}

// A checkpoint written before cundall_strack with a constant kn stopped
// storing kn and ks per contact (Scene::uniform_stiffness) carries them as
// contact columns: read, checked to hold the law's constants (or 0, a pair
// not in contact), and dropped.
void drop_uniform_stiffness(hid_t g, const std::string& name, const Scene::UniformStiffness& u, const std::string& file) {
  const double value = name == "kn" ? u.kn : u.ks;
  for (double v : h5::read_array<double>(g, name))
    if (v != 0.0 && v != value)
      throw InputError(SourceLoc{file, 0, 0}, "contacts/" + name,
                       "the checkpoint's contacts have " + name + " = " + std::to_string(v) +
                           " N/m, the scene's contact law a constant " + std::to_string(value) +
                           " N/m: was it written by another scene?");
}

void read_table(hid_t parent, Table& t, const std::string& file, const Scene::UniformStiffness* uniform = nullptr) {
  h5::Id g = h5::open_group(parent, t.name());
  std::int64_t rows = h5::read_attr_int(g, "rows");
  if (t.name() == "particles" && rows != static_cast<std::int64_t>(t.size()))
    throw InputError(SourceLoc{file, 0, 0}, "particles",
                     "checkpoint has " + std::to_string(rows) + " particles, the scene has " + std::to_string(t.size()));
  t.resize(static_cast<std::size_t>(rows));
  auto present = h5::list(g);
  for (std::size_t i = 0; i < t.column_count(); ++i) {
    const ColumnSpec& s = t.spec(i);
    if (!s.checkpointed) continue;
    if (std::find(present.begin(), present.end(), s.name) == present.end())
      throw InputError(SourceLoc{file, 0, 0}, t.name() + "/" + s.name,
                       "checkpoint lacks this column, which the scene's engines use");
    std::visit(
        [&](auto& v) {
          using T = typename std::decay_t<decltype(v)>::value_type;
          auto data = h5::read_array<T>(g, s.name);
          if (data.size() != static_cast<std::size_t>(rows))
            throw InputError(SourceLoc{file, 0, 0}, t.name() + "/" + s.name, "column length does not match rows");
          v.assign(data.begin(), data.end());  // into the column's own (aligned) storage
        },
        t.storage(i));
  }
  for (const auto& name : present)
    if (!t.has(name)) {
      if (uniform && uniform->set && (name == "kn" || name == "ks")) {
        drop_uniform_stiffness(g, name, *uniform, file);
        continue;
      }
      throw InputError(SourceLoc{file, 0, 0}, t.name() + "/" + name,
                       "checkpoint has a column the scene does not use: was it written by another scene?");
    }
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> v;
  std::size_t a = 0;
  while (a < s.size()) {
    std::size_t b = s.find('\n', a);
    if (b == std::string::npos) b = s.size();
    v.push_back(s.substr(a, b - a));
    a = b + 1;
  }
  return v;
}

// Whether the section headed `header` of `lines` has a line `key=...`.
bool section_has_key(const std::vector<std::string>& lines, const std::string& header, const std::string& key) {
  bool in = header.empty();
  for (const auto& l : lines) {
    if (!l.empty() && l.back() == ':' && l.find('=') == std::string::npos) {
      in = l == header;
      continue;
    }
    if (in && l.compare(0, key.size() + 1, key + "=") == 0) return true;
  }
  return false;
}

// "engine cundall_strack cundall_strack ...: kn=8e10 here, 9e10 in the
// checkpoint": the first line where two state texts differ, with the
// section it belongs to.
std::string first_difference(const std::string& ours, const std::string& theirs) {
  const auto A = split_lines(ours), B = split_lines(theirs);
  std::string section, header;
  for (std::size_t i = 0; i < std::max(A.size(), B.size()); ++i) {
    const std::string a = i < A.size() ? A[i] : "(nothing)", b = i < B.size() ? B[i] : "(nothing)";
    if (a == b) {
      if (!a.empty() && a.back() == ':') section = a.substr(0, a.size() - 1), header = a;
      continue;
    }
    const std::string where = section.empty() ? std::string() : "in " + section + ": ";
    // A parameter the checkpoint's scene did not have (a gouge from before
    // it existed) lines the two up one line apart: name it, not the next line.
    const auto eq = a.find('=');
    if (eq != std::string::npos && !section_has_key(B, header, a.substr(0, eq)))
      return where + "the scene has '" + a + "', a parameter the checkpoint does not have (written by a gouge from " +
             "before it existed, it resumes only with the parameter at its default)";
    return where + "the scene has '" + a + "', the checkpoint '" + b + "'";
  }
  return "";
}

bool is_subsequence(const std::vector<std::string>& small, const std::vector<std::string>& big) {
  std::size_t j = 0;
  for (const auto& line : big)
    if (j < small.size() && small[j] == line) ++j;
  return j == small.size();
}

// A checkpoint written before a parameter existed lacks that parameter's
// line. It is the same state when the scene leaves every such parameter at
// its declared default (a new parameter's default keeps the old behaviour:
// docs/output.md). In order: the checkpoint's lines are a subsequence of the
// scene's, and the scene's lines without its defaulted ones a subsequence of
// the checkpoint's. Returns the scene lines the checkpoint lacks, or nullopt
// when the two differ otherwise.
std::optional<std::vector<std::string>> legacy_match(const std::string& ours, const std::string& ours_given,
                                                     const std::string& theirs) {
  const auto A = split_lines(ours), T = split_lines(theirs);
  if (!is_subsequence(split_lines(ours_given), T)) return std::nullopt;
  std::vector<std::string> missing;
  std::size_t j = 0;
  for (const auto& line : A) {
    if (j < T.size() && T[j] == line)
      ++j;
    else
      missing.push_back(line);
  }
  if (j != T.size()) return std::nullopt;  // the checkpoint has a line the scene lacks
  return missing;
}

// A checkpoint is checked after its tables are read and before anything
// uses them (or the output is opened): an index out of range would crash an
// engine, a non-finite position would be stepped silently.
void validate_state(const Scene& s, const SourceLoc& where) {
  const std::size_t n = s.particles.size();
  const auto& uid = s.particles.col(s.p.uid);
  const auto& grp = s.particles.col(s.p.group);
  std::vector<char> seen(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (uid[i] < 0 || static_cast<std::size_t>(uid[i]) >= n || seen[static_cast<std::size_t>(uid[i])])
      throw InputError(where, "particles/uid",
                       "row " + std::to_string(i) + " has uid " + std::to_string(uid[i]) +
                           (uid[i] >= 0 && static_cast<std::size_t>(uid[i]) < n ? ", a duplicate"
                                                                                  : ", out of range 0.." + std::to_string(n - 1)));
    seen[static_cast<std::size_t>(uid[i])] = 1;
    if (grp[i] < 0 || static_cast<std::size_t>(grp[i]) >= s.group_names.size())
      throw InputError(where, "particles/group",
                       "particle uid " + std::to_string(uid[i]) + " has group index " + std::to_string(grp[i]) + " of " +
                           std::to_string(s.group_names.size()));
  }
  const std::pair<const char*, ColumnId<double>> finite[] = {
      {"x", s.p.x}, {"y", s.p.y}, {"vx", s.p.vx}, {"vy", s.p.vy}, {"omega", s.p.omega}, {"theta", s.p.theta},
      {"radius", s.p.radius}, {"mass", s.p.mass}, {"inertia", s.p.inertia}};
  for (const auto& [name, col] : finite) {
    const auto& v = s.particles.col(col);
    const bool positive = std::string(name) == "radius" || std::string(name) == "mass";
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(v[i]) || (positive && !(v[i] > 0)))
        throw InputError(where, std::string("particles/") + name,
                         "particle uid " + std::to_string(uid[i]) + " has " + name + " = " + std::to_string(v[i]) +
                             (positive ? " (must be finite and positive)" : " (not finite)"));
  }
  // id1 is a particle row; id2 a particle row, or a flat wall as
  // -(wall index + 1) (scene.hpp).
  const auto& a = s.contacts.col(s.c.id1);
  const auto& b = s.contacts.col(s.c.id2);
  const std::int64_t walls = static_cast<std::int64_t>(s.flat_walls.size());
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const bool bad_a = a[k] < 0 || static_cast<std::size_t>(a[k]) >= n;
    const bool bad_b = b[k] >= 0 ? static_cast<std::size_t>(b[k]) >= n || a[k] == b[k] : -static_cast<std::int64_t>(b[k]) > walls;
    if (bad_a || bad_b)
      throw InputError(where, bad_a ? "contacts/id1" : "contacts/id2",
                       "contact row " + std::to_string(k) + " joins particle " + std::to_string(a[k]) + " and " +
                           (b[k] >= 0 ? "particle " + std::to_string(b[k]) : "flat wall " + std::to_string(-static_cast<std::int64_t>(b[k]) - 1)) +
                           ", with " + std::to_string(n) + " particles and " + std::to_string(walls) +
                           " flat walls (out of range, or a particle with itself)");
  }
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// fsync a file (must succeed: a full disk can surface here) or a directory
// (best effort: not every filesystem can sync one).
void fsync_path(const std::string& path, bool must = false) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) {
    if (must) throw Error("cannot open '" + path + "' to sync it: " + std::strerror(errno));
    return;
  }
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0 && must) throw Error("cannot sync '" + path + "' to disk: " + std::strerror(err));
}

void write_checkpoint_file(const std::string& tmp, const Simulation& sim, const CheckpointInfo& info) {
  // Between steps the workspace (the law's force records) is dead: its
  // memory goes back rather than sit beside the engines' saved state.
  sim.scene.workspace.release();
  {
    h5::Id f = h5::create_file(tmp);
    h5::attr(f, "format", std::string("gouge-checkpoint"));
    h5::attr(f, "checkpoint_version", kCheckpointVersion);
    h5::attr(f, "gouge_version", std::string(GOUGE_VERSION));
    h5::attr(f, "git_commit", std::string(gouge::git_commit()));
    h5::attr(f, "scene_path", sim.source.path);
    h5::attr(f, "scene_state", sim.state_defining_yaml());
    h5::attr(f, "scene_state_branch", sim.state_defining_yaml(true));
    h5::attr(f, "scene_resolved", sim.resolved_yaml);
    h5::attr(f, "step", static_cast<std::int64_t>(sim.scene.step));
    h5::attr(f, "time", sim.scene.time);
    h5::attr(f, "dt", sim.scene.dt);
    h5::attr(f, "period", std::vector<double>{sim.scene.cell.period[0], sim.scene.cell.period[1]});
    h5::attr(f, "stop_request", sim.scene.stop_request);
    h5::attr(f, "output_samples", info.samples);
    h5::attr(f, "output_snapshots", info.snapshots);
    h5::write_strings(f, "groups", sim.scene.group_names);
    write_table(f, sim.scene.particles);
    write_table(f, sim.scene.contacts);
    std::vector<std::string> qn;
    std::vector<double> qv;
    for (const auto& q : sim.scene.quantities) {
      if (q.compute) continue;  // the state determines it
      qn.push_back(q.name);
      qv.push_back(q.value);
    }
    std::vector<double> walls;
    for (const auto& w : sim.scene.flat_walls)
      walls.insert(walls.end(), {w.point[0], w.point[1], w.normal[0], w.normal[1], w.velocity[0], w.velocity[1]});
    h5::write_array(f, "flat_walls", walls);
    h5::write_strings(f, "quantity_names", qn);
    h5::write_array(f, "quantity_values", qv);
    h5::Id eg = h5::create_group(f, "engines");
    for (const auto& e : sim.engines) {
      StateStore st;
      e.engine->save_state(st);
      h5::Id g = h5::create_group(eg, e.label);
      h5::attr(g, "type", e.type);
      h5::attr(g, "calls", e.calls);
      h5::attr(g, "seconds", e.seconds);
      for (const auto& [k, v] : st.reals()) h5::write_array(g, k, v);
      for (const auto& [k, v] : st.integers()) h5::write_array(g, k, v);
    }
    h5::flush_file(f, tmp);
  }
}
}  // namespace

void write_checkpoint(const std::string& path, const Simulation& sim, const CheckpointInfo& info) {
  h5::quiet();
  std::string tmp = path + ".tmp";
  // Written under a temporary name, synced, then renamed over the previous
  // checkpoint: a failure at any point (a full disk) removes the temporary
  // and leaves the previous checkpoint as it was.
  try {
    write_checkpoint_file(tmp, sim, info);
    fsync_path(tmp, true);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw Error("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno));
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  auto dir = std::filesystem::path(path).parent_path();
  fsync_path(dir.empty() ? std::string(".") : dir.string());
}

CheckpointInfo read_checkpoint(const std::string& path, Simulation& sim, LoadMode mode) {
  const bool branch = mode == LoadMode::Branch;
  h5::quiet();
  SourceLoc where{path, 0, 0};
  h5::Id f;
  try {
    f = h5::open_file(path, false);
  } catch (const Error& e) {
    throw InputError(where, "", e.what());
  }
  try {
    if (!h5::has_attr(f, "format") || h5::read_attr_string(f, "format") != "gouge-checkpoint")
      throw InputError(where, "format", "not a gouge checkpoint");
    std::int64_t v = h5::read_attr_int(f, "checkpoint_version");
    if (v != kCheckpointVersion)
      throw InputError(where, "checkpoint_version",
                       "checkpoint version " + std::to_string(v) + " is not readable by this gouge (it reads version " +
                           std::to_string(kCheckpointVersion) + ")");
    const char* key = branch ? "scene_state_branch" : "scene_state";
    if (branch && !h5::has_attr(f, key))
      throw InputError(where, key, "this checkpoint was written by a gouge too old to branch from");
    // (A checkpoint from before the speed settings were left out still
    // has their lines: compared without them.)
    const std::string state = sim.without_speed_settings(h5::read_attr_string(f, key)),
                      ours = sim.state_defining_yaml(branch);
    if (state != ours) {
      auto missing = legacy_match(ours, sim.state_defining_yaml(branch, true), state);
      if (!missing && branch)
        throw InputError(where, key,
                         "a branch may change only what happens next (the parameters `gouge describe` marks \"may "
                         "change in a branch\": velocity program, healing law, ...), not the state: " +
                             first_difference(ours, state));
      if (!missing)
        throw InputError(where, key,
                         "the checkpoint was written by a different scene (" + first_difference(ours, state) +
                             "); resume with the scene and --set options that wrote it, or branch from it with --from");
      std::cerr << "gouge: note: " << path << " was written before these parameters existed; their defaults are "
                << "taken: " << join(*missing) << "\n";
    }
    std::vector<std::string> groups = h5::read_strings(f, "groups");
    if (groups != sim.scene.group_names) throw InputError(where, "groups", "particle groups differ from the scene's");
    read_table(f, sim.scene.particles, path);
    read_table(f, sim.scene.contacts, path, &sim.scene.uniform_stiffness);
    validate_state(sim.scene, where);
    // The rows may come back in another order than the scene built them
    // (the collider sorts them): engines keeping rows must find them again.
    ++sim.scene.particles_generation;
    ++sim.scene.contacts_generation;
    sim.scene.step = h5::read_attr_int(f, "step");
    sim.scene.time = h5::read_attr_double(f, "time");
    sim.scene.dt = h5::read_attr_double(f, "dt");
    // The clocks: a step count that cannot be counted on (it is a 64-bit
    // integer incremented every step), a time or a timestep that is not a
    // finite number.
    constexpr std::int64_t kMaxStep = std::int64_t{1} << 53;
    if (sim.scene.step < 0 || sim.scene.step > kMaxStep)
      throw InputError(where, "step", "step " + std::to_string(sim.scene.step) + " is outside 0.." + std::to_string(kMaxStep));
    if (!std::isfinite(sim.scene.time)) throw InputError(where, "time", "the time is not a finite number");
    if (!(std::isfinite(sim.scene.dt) && sim.scene.dt > 0))
      throw InputError(where, "dt", "the timestep is not a finite positive number");
    // A branch goes on after the run it starts from ended: its own engines
    // decide when it stops.
    sim.scene.stop_request = branch ? std::string() : h5::read_attr_string(f, "stop_request");
    auto walls = h5::read_array<double>(f, "flat_walls");
    if (walls.size() != 6 * sim.scene.flat_walls.size())
      throw InputError(where, "flat_walls", "the checkpoint has a different number of flat walls");
    for (std::size_t w = 0; w < sim.scene.flat_walls.size(); ++w) {
      FlatWall& fw = sim.scene.flat_walls[w];
      const double* wv = walls.data() + 6 * w;
      for (int c = 0; c < 6; ++c)
        if (!std::isfinite(wv[c])) throw InputError(where, "flat_walls", "flat wall " + std::to_string(w) + " has a non-finite value");
      if (!(std::hypot(wv[2], wv[3]) > 0)) throw InputError(where, "flat_walls", "flat wall " + std::to_string(w) + " has a zero normal");
      fw.point[0] = wv[0];
      fw.point[1] = wv[1];
      fw.normal[0] = wv[2];
      fw.normal[1] = wv[3];
      fw.velocity[0] = wv[4];
      fw.velocity[1] = wv[5];
    }
    auto qn = h5::read_strings(f, "quantity_names");
    auto qv = h5::read_array<double>(f, "quantity_values");
    for (std::size_t i = 0; i < qn.size() && i < qv.size(); ++i)
      if (std::size_t k = sim.scene.find_quantity(qn[i]); k != Scene::npos && !sim.scene.quantities[k].compute)
        sim.scene.quantities[k].value = qv[i];
    h5::Id eg = h5::open_group(f, "engines");
    for (auto& e : sim.engines) {
      if (!h5::exists(eg, e.label)) throw InputError(where, "engines/" + e.label, "checkpoint has no state for this engine");
      h5::Id g = h5::open_group(eg, e.label);
      StateStore st;
      for (const auto& name : h5::list(g)) {
        h5::Id d(H5Dopen2(g, name.c_str(), H5P_DEFAULT), H5Dclose);
        h5::Id t(H5Dget_type(d), H5Tclose);
        if (H5Tget_class(t) == H5T_INTEGER)
          st.put(name, h5::read_array<std::int64_t>(g, name));
        else
          st.put(name, h5::read_array<double>(g, name));
      }
      if (!branch) {  // a branch is a new run: its timing starts at 0
        e.calls = h5::read_attr_int(g, "calls");
        e.seconds = h5::read_attr_double(g, "seconds");
      }
      // A plugin reads its own state: whatever it throws on a damaged one
      // (an Error, or std::out_of_range from a too-short array) is this
      // checkpoint's fault, named as such.
      try {
        e.engine->load_state(st);
      } catch (const InputError&) {
        throw;
      } catch (const std::exception& ex) {
        throw InputError(where, "engines/" + e.label, std::string("damaged engine state: ") + ex.what());
      }
    }
    if (branch)
      for (auto& e : sim.engines) e.engine->branch(sim.scene);
    CheckpointInfo info;
    info.samples = h5::read_attr_int(f, "output_samples");
    info.snapshots = h5::read_attr_int(f, "output_snapshots");
    if (info.samples < 0 || info.snapshots < 0)
      throw InputError(where, "output_samples", "negative counts of output rows or snapshots");
    return info;
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(where, "", std::string("unreadable checkpoint: ") + e.what());
  }
}

}  // namespace gouge
