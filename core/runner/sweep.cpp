// `gouge sweep`: see sweep.hpp and docs/sweeps.md.
//
// Every case is a separate `gouge run` child (fork/exec of /proc/self/exe).
// OUTDIR/<case>.status (JSON, replaced atomically) is the source of truth;
// OUTDIR/<case>.log is the child's stdout+stderr and, through an flock held
// on it by the sweep and inherited by the child, the claim on the case, so
// two sweep processes (MPI ranks, Slurm array tasks, a user starting the
// same sweep twice) never run one case at once. OUTDIR/index.csv is
// rebuilt from the status files under an flock on OUTDIR/.index.lock.
#include "sweep.hpp"

#include <fcntl.h>
#include <fnmatch.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "cli.hpp"
#include "gouge/h5.hpp"
#include "gouge/params.hpp"
#include "gouge/plugin_loader.hpp"
#include "gouge/simulation.hpp"

namespace fs = std::filesystem;

namespace gouge::sweep {
namespace {

constexpr int kFormatVersion = 1;
constexpr std::size_t kMaxCases = 100000;
constexpr std::size_t kMaxNameLength = 100;

// ---------------------------------------------------------------------------
// Values as compact flow YAML.

bool same_tree(const ConfigNode& a, const ConfigNode& b) {
  if (a.kind() != b.kind()) return false;
  switch (a.kind()) {
    case ConfigNode::Kind::Null: return true;
    case ConfigNode::Kind::Scalar: return a.text() == b.text();
    case ConfigNode::Kind::Sequence:
      if (a.items().size() != b.items().size()) return false;
      for (std::size_t i = 0; i < a.items().size(); ++i)
        if (!same_tree(a.items()[i], b.items()[i])) return false;
      return true;
    case ConfigNode::Kind::Map:
      if (a.entries().size() != b.entries().size()) return false;
      for (std::size_t i = 0; i < a.entries().size(); ++i)
        if (a.entries()[i].key != b.entries()[i].key || !same_tree(a.entries()[i].value, b.entries()[i].value))
          return false;
      return true;
  }
  return false;
}

bool plain_scalar_ok(const std::string& s) {
  if (s.empty()) return false;
  if (std::isspace(static_cast<unsigned char>(s.front())) || std::isspace(static_cast<unsigned char>(s.back()))) return false;
  if (std::string("!&*|>'\"%@`#?:-").find(s[0]) != std::string::npos) {
    // "-1.5" and "-9.81 m/s^2" are plain; "- x", "-", "?" and the like are not.
    if (!(s[0] == '-' && s.size() > 1 && s[1] != ' ')) return false;
  }
  for (unsigned char c : s)
    if (c < 0x20 || c == 0x7f || std::string(",[]{}#").find(static_cast<char>(c)) != std::string::npos) return false;
  if (s.find(": ") != std::string::npos || s.back() == ':' || s.find(" #") != std::string::npos) return false;
  std::string lower;
  for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return !(lower == "~" || lower == "null");
}

std::string double_quoted(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    if (c == '"') o += "\\\"";
    else if (c == '\\') o += "\\\\";
    else if (c == '\n') o += "\\n";
    else if (c == '\t') o += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += static_cast<char>(c);
    }
  }
  return o + "\"";
}

std::string flow_raw(const ConfigNode& n) {
  switch (n.kind()) {
    case ConfigNode::Kind::Null: return "null";
    case ConfigNode::Kind::Scalar: return plain_scalar_ok(n.text()) ? n.text() : double_quoted(n.text());
    case ConfigNode::Kind::Sequence: {
      std::string o = "[";
      for (std::size_t i = 0; i < n.items().size(); ++i) o += (i ? ", " : "") + flow_raw(n.items()[i]);
      return o + "]";
    }
    case ConfigNode::Kind::Map: {
      std::string o = "{";
      for (std::size_t i = 0; i < n.entries().size(); ++i) {
        const auto& e = n.entries()[i];
        o += (i ? ", " : "") + (plain_scalar_ok(e.key) ? e.key : double_quoted(e.key)) + ": " + flow_raw(e.value);
      }
      return o + "}";
    }
  }
  return "null";
}

// The value as one line of YAML that parses back to the same tree (checked;
// yaml-cpp's own block text is the fallback).
std::string flow(const ConfigNode& n) {
  std::string f = flow_raw(n);
  try {
    if (same_tree(parse_yaml(f, "flow"), n)) return f;
  } catch (const Error&) {
  }
  return n.to_yaml();
}

// ---------------------------------------------------------------------------
// Parsing the sweep file.

const ParamList& sweep_params() {
  static const ParamList p = {
      Param::integer("sweep", "sweep file format version; only 1 exists"),
      Param::path("scene", "the scene file, relative to the sweep file"),
      Param::string("output_dir", "directory of the cases' files, relative to the working directory; "
                                  "default: out/<stem of the sweep file>").opt(),
      Param::integer("threads", "--threads of every case").def("1").bounds(1, 1024),
      Param::raw("set", "--set overrides common to all cases: a list of key.path=value or a mapping").opt(),
      Param::raw("args", "extra gouge-run arguments common to all cases, passed verbatim").opt(),
      Param::raw("grid", "key paths, each with a list of values; the cases are their cartesian product").opt(),
      Param::raw("cases", "explicit cases: {name, set, args}").opt(),
      Param::raw("sbatch", "extra #SBATCH options of the script `--slurm` writes, e.g. [--time=12:00:00]").opt(),
  };
  return p;
}

const ParamList& case_params() {
  static const ParamList p = {
      Param::string("name", "the case's name (file names OUTDIR/<name>.*); default: derived from its parameters").opt(),
      Param::raw("set", "--set overrides of this case: a mapping or a list of key.path=value").opt(),
      Param::raw("args", "extra gouge-run arguments of this case, passed verbatim").opt(),
  };
  return p;
}

void check_key_path(const std::string& key, const SourceLoc& loc) {
  if (key.empty()) throw InputError(loc, key, "empty key path");
  if (key.find('=') != std::string::npos) throw InputError(loc, key, "a key path cannot contain '='");
  if (key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos)
    throw InputError(loc, key, "empty segment in key path");
}

// `set:` as a list of "key.path=value" or as a mapping of key paths to values.
std::vector<Setting> parse_settings(const ConfigNode& n, const std::string& what) {
  std::vector<Setting> out;
  if (n.is_null()) return out;
  if (n.is_sequence()) {
    for (const auto& item : n.items()) {
      if (!item.is_scalar())
        throw InputError(item.loc(), what, std::string("expected key.path=value (as for --set), got ") + item.kind_name());
      const std::string& t = item.text();
      auto eq = t.find('=');
      if (eq == std::string::npos || eq == 0)
        throw InputError(item.loc(), what, "expected key.path=value (as for --set), got '" + t + "'");
      Setting s;
      s.key = t.substr(0, eq);
      check_key_path(s.key, item.loc());
      s.value = t.substr(eq + 1);
      s.assignment = t;
      s.loc = item.loc();
      out.push_back(s);
    }
  } else if (n.is_map()) {
    for (const auto& e : n.entries()) {
      check_key_path(e.key, e.key_loc);
      Setting s;
      s.key = e.key;
      s.value = flow(e.value);
      s.assignment = e.key + "=" + s.value;
      s.loc = e.value.loc().line > 0 ? e.value.loc() : e.key_loc;
      out.push_back(s);
    }
  } else {
    throw InputError(n.loc(), what, std::string("expected a list of key.path=value or a mapping of key paths to values, got ") +
                                        n.kind_name());
  }
  std::set<std::string> seen;
  for (const auto& s : out)
    if (!seen.insert(s.key).second) throw InputError(s.loc, s.key, "key path given twice in the same `" + what + "`");
  return out;
}

std::vector<std::string> parse_args(const ConfigNode& n, const std::string& what) {
  std::vector<std::string> out;
  if (n.is_null()) return out;
  if (!n.is_sequence())
    throw InputError(n.loc(), what, std::string("expected a list of arguments, e.g. [--from, x.ckpt.h5], got ") + n.kind_name());
  for (const auto& item : n.items()) {
    if (!item.is_scalar()) throw InputError(item.loc(), what, std::string("expected an argument, got ") + item.kind_name());
    const std::string& a = item.text();
    for (const char* own : {"-o", "--output", "--threads", "-j", "--resume"}) {
      if (a == own || a.rfind(std::string(own) + "=", 0) == 0)
        throw InputError(item.loc(), what, "'" + a + "' is set by the sweep itself (output OUTDIR/<case>.h5, `threads:`, "
                                           "resuming from OUTDIR/<case>.ckpt.h5); remove it");
    }
    out.push_back(a);
  }
  return out;
}

std::string sanitize(const std::string& v, bool keep_underscore) {
  std::string o;
  for (unsigned char c : v) {
    if (std::isalnum(c) || c == '.' || c == '+' || c == '-') o += static_cast<char>(c);
    else if (c == '_' && keep_underscore) o += '_';
    else if (c == ' ' || c == '[' || c == ']' || c == '{' || c == '}' || c == '"' || c == '\'' || c == '^') continue;
    else o += '_';
  }
  std::string c;
  for (char ch : o)
    if (!(ch == '_' && !c.empty() && c.back() == '_')) c += ch;
  while (!c.empty() && c.front() == '_' && !keep_underscore) c.erase(c.begin());
  while (!c.empty() && c.back() == '_' && !keep_underscore) c.pop_back();
  return c;
}

std::vector<std::string> split_dots(const std::string& k) {
  std::vector<std::string> s;
  std::string cur;
  for (char c : k) {
    if (c == '.') {
      s.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  s.push_back(cur);
  return s;
}

std::string suffix(const std::vector<std::string>& segs, std::size_t n) {
  std::string o;
  for (std::size_t i = segs.size() - std::min(n, segs.size()); i < segs.size(); ++i) o += (o.empty() ? "" : ".") + segs[i];
  return o;
}

// The shortest trailing part of each key path (in segments) that no other key shares.
std::map<std::string, std::string> short_names(const std::vector<std::string>& keys) {
  std::map<std::string, std::string> out;
  for (const auto& k : keys) {
    auto segs = split_dots(k);
    std::string pick = k;
    for (std::size_t n = 1; n <= segs.size(); ++n) {
      std::string s = suffix(segs, n);
      bool unique = true;
      for (const auto& other : keys)
        if (other != k && suffix(split_dots(other), n) == s) unique = false;
      if (unique) {
        pick = s;
        break;
      }
    }
    out[k] = sanitize(pick, true);
  }
  return out;
}

bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > kMaxNameLength) return false;
  if (!(std::isalnum(static_cast<unsigned char>(n[0])) || n[0] == '_')) return false;
  for (unsigned char c : n)
    if (!(std::isalnum(c) || std::string("._=,+-").find(static_cast<char>(c)) != std::string::npos)) return false;
  return true;
}

bool reserved_name(const std::string& n) {
  auto ends = [&](const std::string& s) { return n.size() >= s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0; };
  return n == "index" || ends(".ckpt") || ends(".tmp") || ends(".status") || ends(".failed");
}

}  // namespace

Sweep load(const std::string& path) {
  Sweep sw;
  sw.path = path;
  sw.abs_path = fs::absolute(path).lexically_normal().string();
  std::ifstream in(path);
  if (!in) throw InputError(SourceLoc{"command line", 0, 0}, "", "cannot open sweep file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  ConfigNode root = parse_yaml(ss.str(), path);
  if (!root.is_map()) throw InputError(root.loc(), "", "a sweep file must be a mapping of keys to values");
  Params p = parse_params(root, sweep_params(), "sweep file");

  if (p.integer("sweep") != kFormatVersion)
    throw InputError(p.loc("sweep"), "sweep",
                     "unsupported sweep format version " + std::to_string(p.integer("sweep")) + "; this gouge reads version 1");

  sw.scene_loc = p.loc("scene");
  sw.scene = fs::absolute(p.str("scene")).lexically_normal().string();
  if (p.str("scene").empty()) throw InputError(sw.scene_loc, "scene", "expected a scene file name");
  {
    std::error_code ec;
    if (!fs::is_regular_file(sw.scene, ec))
      throw InputError(sw.scene_loc, "scene", "cannot open scene file '" + p.str("scene") + "' (relative names are relative to the sweep file)");
  }
  std::string out = p.has("output_dir") ? p.str("output_dir") : "out/" + fs::path(path).stem().string();
  sw.output_loc = p.has("output_dir") ? p.loc("output_dir") : root.loc();
  if (out.empty()) throw InputError(sw.output_loc, "output_dir", "expected a directory name");
  sw.output_dir = fs::absolute(out).lexically_normal().string();
  while (sw.output_dir.size() > 1 && sw.output_dir.back() == '/') sw.output_dir.pop_back();
  sw.threads = static_cast<int>(p.integer("threads"));
  if (p.has("set")) sw.common = parse_settings(p.raw("set"), "set");
  if (p.has("args")) sw.args = parse_args(p.raw("args"), "args");
  if (p.has("sbatch")) {
    const ConfigNode& sb = p.raw("sbatch");
    if (!sb.is_sequence() && !sb.is_null())
      throw InputError(sb.loc(), "sbatch", std::string("expected a list of sbatch options, e.g. [--time=12:00:00], got ") + sb.kind_name());
    for (const auto& item : sb.items()) {
      if (!item.is_scalar() || item.text().rfind("-", 0) != 0 || item.text().find('\n') != std::string::npos)
        throw InputError(item.loc(), "sbatch", "expected an sbatch option such as --time=12:00:00, got '" + flow(item) + "'");
      sw.sbatch.push_back(item.text());
    }
  }

  // The grid: keys in the order written, each with a non-empty list of values.
  struct Axis {
    std::string key;
    SourceLoc key_loc;
    std::vector<const ConfigNode*> values;
  };
  std::vector<Axis> axes;
  SourceLoc grid_loc = root.loc();
  if (p.has("grid")) {
    const ConfigNode& g = p.raw("grid");
    grid_loc = g.loc();
    if (!g.is_map() && !g.is_null())
      throw InputError(g.loc(), "grid", std::string("expected a mapping of key paths to lists of values, got ") + g.kind_name());
    if (g.is_map()) {
      for (const auto& e : g.entries()) {
        check_key_path(e.key, e.key_loc);
        if (!e.value.is_sequence())
          throw InputError(e.value.loc().line > 0 ? e.value.loc() : e.key_loc, e.key,
                           std::string("expected a list of values, e.g. [0.1, 0.3], got ") + e.value.kind_name());
        if (e.value.items().empty()) throw InputError(e.key_loc, e.key, "empty list of values: a grid key needs at least one");
        Axis a{e.key, e.key_loc, {}};
        std::set<std::string> seen;
        for (const auto& v : e.value.items()) {
          if (!seen.insert(flow(v)).second)
            throw InputError(v.loc(), e.key, "value '" + flow(v) + "' appears twice in this grid list");
          a.values.push_back(&v);
        }
        axes.push_back(a);
      }
    }
  }
  for (const auto& a : axes)
    for (const auto& s : sw.common)
      if (s.key == a.key)
        throw InputError(a.key_loc, a.key, "also in the common `set:` (line " + std::to_string(s.loc.line) + "); give it in one place");

  // Grid cases, row-major: the last key varies fastest.
  std::size_t n_grid = axes.empty() ? 0 : 1;
  for (const auto& a : axes) {
    n_grid *= a.values.size();
    if (n_grid > kMaxCases) throw InputError(a.key_loc, a.key, "the grid has more than " + std::to_string(kMaxCases) + " cases");
  }
  for (std::size_t k = 0; k < n_grid; ++k) {
    Case c;
    c.loc = grid_loc;
    std::size_t rest = k;
    std::vector<std::size_t> idx(axes.size());
    for (std::size_t j = axes.size(); j-- > 0;) {
      idx[j] = rest % axes[j].values.size();
      rest /= axes[j].values.size();
    }
    for (std::size_t j = 0; j < axes.size(); ++j) {
      const ConfigNode& v = *axes[j].values[idx[j]];
      Setting s;
      s.key = axes[j].key;
      s.value = flow(v);
      s.assignment = s.key + "=" + s.value;
      s.loc = v.loc().line > 0 ? v.loc() : axes[j].key_loc;
      c.settings.push_back(s);
    }
    sw.cases.push_back(c);
  }

  // Explicit cases.
  std::vector<std::optional<std::string>> given_names(sw.cases.size());
  std::vector<SourceLoc> name_locs(sw.cases.size());
  if (p.has("cases")) {
    const ConfigNode& cs = p.raw("cases");
    if (!cs.is_sequence() && !cs.is_null())
      throw InputError(cs.loc(), "cases", std::string("expected a list of cases, got ") + cs.kind_name());
    if (cs.is_sequence()) {
      for (std::size_t i = 0; i < cs.items().size(); ++i) {
        const ConfigNode& item = cs.items()[i];
        if (!item.is_map())
          throw InputError(item.loc(), "cases", std::string("expected a case {name: ..., set: {...}, args: [...]}, got ") + item.kind_name());
        Params cp = parse_params(item, case_params(), "sweep case " + std::to_string(i));
        Case c;
        c.loc = item.loc();
        c.explicit_case = true;
        if (cp.has("set")) c.settings = parse_settings(cp.raw("set"), "set");
        if (cp.has("args")) c.args = parse_args(cp.raw("args"), "args");
        for (const auto& s : c.settings)
          for (const auto& cm : sw.common)
            if (s.key == cm.key)
              throw InputError(s.loc, s.key, "also in the common `set:` (line " + std::to_string(cm.loc.line) + "); give it in one place");
        if (cp.has("name")) {
          const std::string& nm = cp.str("name");
          if (!valid_name(nm))
            throw InputError(cp.loc("name"), "name", "'" + nm + "' is not a usable case name: use up to " + std::to_string(kMaxNameLength) +
                                                         " letters, digits and . _ = , + - (starting with a letter, digit or _)");
          if (reserved_name(nm))
            throw InputError(cp.loc("name"), "name", "'" + nm + "' would clash with the sweep's own files (index.csv, *.ckpt.h5, ...)");
          given_names.push_back(nm);
        } else {
          given_names.push_back(std::nullopt);
        }
        name_locs.push_back(cp.has("name") ? cp.loc("name") : item.loc());
        sw.cases.push_back(c);
        if (sw.cases.size() > kMaxCases) throw InputError(item.loc(), "cases", "more than " + std::to_string(kMaxCases) + " cases");
      }
    }
  }
  if (sw.cases.empty())
    throw InputError(grid_loc, "grid", "the sweep has no cases: give a `grid:` of key paths with lists of values, and/or `cases:`");

  // Parameter keys: grid keys, then the explicit cases' keys in order of appearance.
  for (const auto& a : axes) sw.keys.push_back(a.key);
  for (const auto& c : sw.cases)
    for (const auto& s : c.settings)
      if (std::find(sw.keys.begin(), sw.keys.end(), s.key) == sw.keys.end()) sw.keys.push_back(s.key);

  // Names: given, or derived from the parameters ("damping=0.1,rolling=0"),
  // or case_NNN when that is empty, too long, or not unique.
  auto shorts = short_names(sw.keys);
  std::size_t width = std::max<std::size_t>(3, std::to_string(sw.cases.size() - 1).size());
  auto numbered = [&](std::size_t i) {
    std::string d = std::to_string(i);
    return "case_" + std::string(width - std::min(width, d.size()), '0') + d;
  };
  std::vector<std::string> derived(sw.cases.size());
  std::map<std::string, int> count;
  for (std::size_t i = 0; i < sw.cases.size(); ++i) {
    sw.cases[i].index = i;
    if (given_names[i]) continue;
    std::string nm;
    for (const auto& s : sw.cases[i].settings) nm += (nm.empty() ? "" : ",") + shorts[s.key] + "=" + sanitize(s.value, false);
    if (!valid_name(nm) || reserved_name(nm)) nm.clear();
    derived[i] = nm;
    if (!nm.empty()) ++count[nm];
  }
  for (std::size_t i = 0; i < sw.cases.size(); ++i) {
    if (given_names[i]) sw.cases[i].name = *given_names[i];
    else sw.cases[i].name = (derived[i].empty() || count[derived[i]] > 1) ? numbered(i) : derived[i];
  }
  std::map<std::string, std::size_t> taken;
  for (std::size_t i = 0; i < sw.cases.size(); ++i) {
    auto [it, fresh] = taken.emplace(sw.cases[i].name, i);
    if (!fresh) {
      std::size_t j = given_names[i] ? i : it->second;
      throw InputError(name_locs[j].line > 0 ? name_locs[j] : sw.cases[j].loc, "name",
                       "case name '" + sw.cases[i].name + "' is used by cases " + std::to_string(it->second) + " and " +
                           std::to_string(i) + "; names must be unique");
    }
  }
  return sw;
}

// ---------------------------------------------------------------------------
// The running sweep.
namespace {

std::atomic<int> g_signal{0};
std::atomic<int> g_signal_count{0};
extern "C" void on_sweep_signal(int sig) {
  g_signal.store(sig);
  g_signal_count.fetch_add(1);
}

std::string host_name() {
  char b[256] = {0};
  if (::gethostname(b, sizeof b - 1) != 0) return "unknown";
  return b;
}

double epoch_now() {
  timespec ts{};
  ::clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double mono_now() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
std::string iso_time(double epoch) {
  std::time_t t = static_cast<std::time_t>(epoch);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}
std::string fmt_num(double v, const char* f = "%.3f") {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string json_str(const std::string& s) { return double_quoted(s); }

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_./=,+-:@%^") == std::string::npos)
    return s;
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void fsync_dir(const std::string& dir) {
  int d = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (d >= 0) {
    ::fsync(d);
    ::close(d);
  }
}

// Write to a temporary file next to `path`, fsync, rename over `path` (or,
// with only_if_absent, link it to `path`, which fails if `path` exists).
void write_atomic(const std::string& path, const std::string& text, bool only_if_absent = false) {
  static const std::string tag = host_name() + "." + std::to_string(::getpid());
  std::string tmp = path + ".tmp." + tag;
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot write '" + tmp + "': " + std::strerror(errno));
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    ssize_t w = ::write(fd, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) {
      int e = errno;
      ::close(fd);
      throw Error("cannot write '" + tmp + "': " + std::strerror(e));
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  ::fsync(fd);
  ::close(fd);
  if (only_if_absent) {
    int rc = ::link(tmp.c_str(), path.c_str());
    int e = errno;
    ::unlink(tmp.c_str());
    if (rc != 0 && e != EEXIST) throw Error("cannot create '" + path + "': " + std::strerror(e));
    fsync_dir(fs::path(path).parent_path().string());
    return;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) throw Error("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno));
  fsync_dir(fs::path(path).parent_path().string());
}

// flock with a retry on EINTR; returns 0, EWOULDBLOCK, or another errno.
int lock_fd(int fd, bool wait) {
  for (;;) {
    if (::flock(fd, LOCK_EX | (wait ? 0 : LOCK_NB)) == 0) return 0;
    if (errno == EINTR) continue;
    return errno;
  }
}

struct Status {
  bool exists = false;
  bool readable = false;
  std::string state = "pending";
  std::optional<long> exit_code;
  double wall_seconds = 0;
  long attempts = 0;
  std::vector<std::string> command;
  std::vector<std::string> case_command;
  std::string host;
  long pid = 0;
};

// Skip: finished. Adopt: the status says running, but the run finished
// while no sweep watched it (the sweep was killed): record it as finished.
enum class Action { Skip, Adopt, Resume, Fresh };
const char* to_string(Action a) {
  return a == Action::Skip ? "skip" : a == Action::Adopt ? "skip" : a == Action::Resume ? "resume" : "run";
}

// The output's own `status` attribute ("" if the file cannot be read, e.g.
// because a run still holds it) and its `wall_seconds` (this process's part).
std::string output_status(const std::string& path, double* wall = nullptr) {
  try {
    h5::quiet();
    h5::Id f = h5::open_file(path, false);
    if (wall && h5::has_attr(f, "wall_seconds")) *wall = h5::read_attr_double(f, "wall_seconds");
    return h5::has_attr(f, "status") ? h5::read_attr_string(f, "status") : "";
  } catch (const std::exception&) {
    return "";
  }
}

class Runner {
 public:
  Runner(const Sweep& sw, int rank, int ranks) : sw_(sw), rank_(rank), ranks_(ranks), host_(host_name()) {
    char b[4096];
    ssize_t n = ::readlink("/proc/self/exe", b, sizeof b - 1);
    if (n <= 0) throw Error("cannot find the gouge binary (/proc/self/exe)");
    exe_ = std::string(b, static_cast<std::size_t>(n));
  }

  const std::string& exe() const { return exe_; }
  std::string file(const Case& c, const char* ext) const { return sw_.output_dir + "/" + c.name + ext; }
  std::string h5(const Case& c) const { return file(c, ".h5"); }
  std::string ckpt(const Case& c) const { return file(c, ".ckpt.h5"); }
  std::string log(const Case& c) const { return file(c, ".log"); }
  std::string status_path(const Case& c) const { return file(c, ".status"); }

  // gouge run SCENE --set common... --set case... [args] [case args]
  //           --set output.checkpoint=CKPT --threads T -o H5 [--resume CKPT]
  // A resume leaves out `--from X` (the runner takes one or the other): a
  // branched run's own checkpoint holds its whole state.
  std::vector<std::string> command(const Case& c, bool resume) const {
    std::vector<std::string> v = {exe_, "run", sw_.scene};
    for (const auto& s : sw_.common) v.insert(v.end(), {"--set", s.assignment});
    for (const auto& s : c.settings) v.insert(v.end(), {"--set", s.assignment});
    for (const auto* list : {&sw_.args, &c.args})
      for (std::size_t k = 0; k < list->size(); ++k) {
        const std::string& a = (*list)[k];
        if (resume && a == "--from" && k + 1 < list->size()) {
          ++k;
          continue;
        }
        if (resume && a.rfind("--from=", 0) == 0) continue;
        v.push_back(a);
      }
    v.insert(v.end(), {"--set", "output.checkpoint=" + ckpt(c), "--threads", std::to_string(sw_.threads), "-o", h5(c)});
    if (resume) v.insert(v.end(), {"--resume", ckpt(c)});
    return v;
  }
  // The command without the binary and --resume: what must not change for a
  // finished case to count as finished with the current sweep file (taken
  // from the fresh command, `case_command` in the status file).
  static std::vector<std::string> fingerprint(const std::vector<std::string>& cmd) {
    std::vector<std::string> f;
    for (std::size_t i = 1; i < cmd.size(); ++i) {
      if (cmd[i] == "--resume" && i + 1 < cmd.size()) {
        ++i;
        continue;
      }
      f.push_back(cmd[i]);
    }
    return f;
  }

  Status read_status(const Case& c) const {
    Status st;
    std::string path = status_path(c);
    std::error_code ec;
    if (!fs::exists(path, ec)) return st;
    st.exists = true;
    try {
      ConfigNode n = parse_yaml(read_file(path), path);
      const ConfigNode* s = n.is_map() ? n.find("state") : nullptr;
      if (!s || !s->is_scalar()) throw Error("no state");
      st.state = s->text();
      if (const ConfigNode* e = n.find("exit_code"); e && e->is_scalar()) st.exit_code = std::strtol(e->text().c_str(), nullptr, 10);
      if (const ConfigNode* w = n.find("wall_seconds"); w && w->is_scalar()) st.wall_seconds = std::strtod(w->text().c_str(), nullptr);
      if (const ConfigNode* a = n.find("attempts"); a && a->is_scalar()) st.attempts = std::strtol(a->text().c_str(), nullptr, 10);
      if (const ConfigNode* h = n.find("host"); h && h->is_scalar()) st.host = h->text();
      if (const ConfigNode* p = n.find("pid"); p && p->is_scalar()) st.pid = std::strtol(p->text().c_str(), nullptr, 10);
      if (const ConfigNode* cm = n.find("command"); cm && cm->is_sequence())
        for (const auto& i : cm->items()) st.command.push_back(i.text());
      if (const ConfigNode* cm = n.find("case_command"); cm && cm->is_sequence())
        for (const auto& i : cm->items()) st.case_command.push_back(i.text());
      st.readable = true;
    } catch (const std::exception&) {
      st.state = "unreadable";
    }
    return st;
  }

  // True when some process holds the case's log (a run is going on).
  bool busy(const Case& c) const {
    int fd = ::open(log(c).c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd < 0) return false;
    bool held = lock_fd(fd, false) == EWOULDBLOCK;
    ::close(fd);
    return held;
  }

  Action decide(const Case& c, const Status& st) const {
    std::error_code ec;
    bool have_h5 = fs::exists(h5(c), ec), have_ckpt = fs::exists(ckpt(c), ec);
    if (st.state == "finished" && have_h5) return Action::Skip;
    if ((st.state == "running" || st.state == "unreadable") && have_h5 && output_status(h5(c)).rfind("finished", 0) == 0)
      return Action::Adopt;
    if ((st.state == "interrupted" || st.state == "running" || st.state == "unreadable") && have_h5 && have_ckpt)
      return Action::Resume;
    return Action::Fresh;
  }

  struct Record {
    std::string state;
    std::optional<long> exit_code;
    std::optional<int> signal;
    double wall_seconds = 0;
    long attempts = 0;
    bool resumed = false;
    double started = 0, ended = 0;  // epoch seconds; 0 = not yet
    long pid = 0;
    std::vector<std::string> command;
  };

  void write_status(const Case& c, const Record& r, bool only_if_absent = false) const {
    std::ostringstream o;
    auto opt_num = [](auto v) { return v ? std::to_string(*v) : std::string("null"); };
    o << "{\n"
      << "  \"format\": \"gouge-sweep-status\",\n"
      << "  \"version\": 1,\n"
      << "  \"sweep\": " << json_str(sw_.abs_path) << ",\n"
      << "  \"case\": " << json_str(c.name) << ",\n"
      << "  \"index\": " << c.index << ",\n"
      << "  \"state\": " << json_str(r.state) << ",\n"
      << "  \"exit_code\": " << opt_num(r.exit_code) << ",\n"
      << "  \"signal\": " << opt_num(r.signal) << ",\n"
      << "  \"wall_seconds\": " << fmt_num(r.wall_seconds, "%.6f") << ",\n"
      << "  \"attempts\": " << r.attempts << ",\n"
      << "  \"resumed\": " << (r.resumed ? "true" : "false") << ",\n"
      << "  \"started\": " << (r.started > 0 ? json_str(iso_time(r.started)) : "null") << ",\n"
      << "  \"ended\": " << (r.ended > 0 ? json_str(iso_time(r.ended)) : "null") << ",\n"
      << "  \"started_epoch\": " << (r.started > 0 ? fmt_num(r.started, "%.6f") : "null") << ",\n"
      << "  \"ended_epoch\": " << (r.ended > 0 ? fmt_num(r.ended, "%.6f") : "null") << ",\n"
      << "  \"host\": " << json_str(host_) << ",\n"
      << "  \"pid\": " << r.pid << ",\n"
      << "  \"sweep_pid\": " << ::getpid() << ",\n"
      << "  \"rank\": " << rank_ << ",\n"
      << "  \"ranks\": " << ranks_ << ",\n"
      << "  \"file\": " << json_str(h5(c)) << ",\n"
      << "  \"log\": " << json_str(log(c)) << ",\n"
      << "  \"checkpoint\": " << json_str(ckpt(c)) << ",\n"
      << "  \"parameters\": {";
    for (std::size_t i = 0; i < c.settings.size(); ++i)
      o << (i ? ", " : "") << json_str(c.settings[i].key) << ": " << json_str(c.settings[i].value);
    o << "},\n  \"command\": [";
    for (std::size_t i = 0; i < r.command.size(); ++i) o << (i ? ", " : "") << json_str(r.command[i]);
    o << "],\n  \"case_command\": [";
    auto fresh = command(c, false);
    for (std::size_t i = 0; i < fresh.size(); ++i) o << (i ? ", " : "") << json_str(fresh[i]);
    o << "]\n}\n";
    write_atomic(status_path(c), o.str(), only_if_absent);
  }

  static std::string csv(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos && (s.empty() || (s.front() != ' ' && s.back() != ' '))) return s;
    std::string o = "\"";
    for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
    return o + "\"";
  }

  // Rebuilds OUTDIR/index.csv from the status files, under OUTDIR/.index.lock.
  void write_index() const {
    std::string lock = sw_.output_dir + "/.index.lock";
    int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd >= 0) lock_fd(fd, true);
    std::ostringstream o;
    o << "case";
    for (const auto& k : sw_.keys) o << "," << csv(k);
    o << ",file,status,exit_code,wall_seconds\n";
    for (const auto& c : sw_.cases) {
      Status st = read_status(c);
      o << csv(c.name);
      for (const auto& k : sw_.keys) {
        std::string v;
        for (const auto& s : c.settings)
          if (s.key == k) v = s.value;
        o << "," << csv(v);
      }
      o << "," << csv(c.name + ".h5") << "," << st.state << "," << (st.exit_code ? std::to_string(*st.exit_code) : "") << ","
        << (st.readable && st.state != "pending" ? fmt_num(st.wall_seconds) : "") << "\n";
    }
    try {
      write_atomic(sw_.output_dir + "/index.csv", o.str());
    } catch (...) {
      if (fd >= 0) ::close(fd);
      throw;
    }
    if (fd >= 0) ::close(fd);
  }

  std::string prefix() const { return ranks_ > 1 ? "[rank " + std::to_string(rank_) + "/" + std::to_string(ranks_) + "] " : ""; }

  // What went wrong, from the log of the latest attempt: the runner's first
  // "gouge: ..." line (its errors all start so), or else the last line.
  static std::string log_tail(const std::string& path) {
    std::string t = read_file(path);
    auto h = t.rfind("# gouge sweep: ");
    if (h != std::string::npos) t = t.substr(h);
    std::istringstream in(t);
    std::string line, last;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (line.rfind("gouge: ", 0) == 0) return line;
      last = line;
    }
    return last;
  }

  struct Running {
    std::size_t index;
    pid_t pid;
    int log_fd;
    double t0;
    Record rec;
  };

  // Claims a case (flock on its log), decides, and starts the child. Returns
  // false when nothing was started.
  bool launch(const Case& c, std::vector<Running>& running) {
    std::string logp = log(c);
    int fd = ::open(logp.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) throw Error("cannot open '" + logp + "': " + std::strerror(errno));
    int lk = lock_fd(fd, false);
    if (lk == EWOULDBLOCK) {
      ::close(fd);
      std::cout << prefix() << "[" << c.index << "] " << c.name << ": busy (another process holds its log); left to it\n";
      ++busy_;
      return false;
    }
    if (lk != 0 && !warned_lock_) {
      std::cerr << "gouge sweep: warning: cannot lock files in " << sw_.output_dir << " (" << std::strerror(lk)
                << "); do not run two sweeps of this output at once\n";
      warned_lock_ = true;
    }
    Status st = read_status(c);
    Action act = decide(c, st);
    if (act == Action::Skip) {
      ::close(fd);
      note_finished_skip(c, st);
      return false;
    }
    if (act == Action::Adopt) {
      Record rec;
      rec.state = "finished";
      rec.exit_code = 0;
      rec.attempts = st.attempts;
      double wall = 0;
      output_status(h5(c), &wall);
      rec.wall_seconds = st.wall_seconds + wall;  // the status of a running case holds the earlier attempts' time
      rec.pid = st.pid;
      rec.command = st.command.empty() ? command(c, false) : st.command;
      rec.ended = epoch_now();
      write_status(c, rec);
      write_index();
      ::close(fd);
      ++finished_;
      std::cout << prefix() << "[" << c.index << "] " << c.name
                << ": its run finished while no sweep was watching (the output says so); recorded as finished\n";
      return false;
    }
    std::error_code ec;
    if (act == Action::Fresh) {
      // A fresh run must not be resumed later from an older run's checkpoint.
      fs::remove(ckpt(c), ec);
      fs::remove(ckpt(c) + ".tmp", ec);
      if (::ftruncate(fd, 0) != 0) { /* the log then keeps the old text above the new header */ }
    }
    Record rec;
    rec.command = command(c, act == Action::Resume);
    rec.attempts = st.attempts + 1;
    rec.resumed = act == Action::Resume;
    rec.state = "running";
    rec.started = epoch_now();
    double prior = act == Action::Resume ? st.wall_seconds : 0.0;
    std::ostringstream hdr;
    hdr << "# gouge sweep: case " << c.index << " '" << c.name << "', attempt " << rec.attempts << ", "
        << (act == Action::Resume ? "resumed from " + ckpt(c) : std::string("fresh run")) << ", " << iso_time(rec.started) << " on "
        << host_ << "\n# command:";
    for (const auto& a : rec.command) hdr << " " << shell_quote(a);
    hdr << "\n";
    std::string h = hdr.str();
    if (::write(fd, h.data(), h.size()) < 0) { /* a log that cannot take the header will not take the run either */ }

    std::vector<char*> argv;
    std::vector<std::string> args = rec.command;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fd);
      throw Error(std::string("fork failed: ") + std::strerror(errno));
    }
    if (pid == 0) {
      // Only async-signal-safe calls until exec. The child inherits the
      // log's open file description as stdout+stderr, and with it the flock:
      // the claim lasts as long as the run, even if the sweep is killed.
      int nul = ::open("/dev/null", O_RDONLY);
      if (nul > 0) {
        ::dup2(nul, 0);
        if (nul > 2) ::close(nul);
      }
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      sigset_t none;
      sigemptyset(&none);
      ::sigprocmask(SIG_SETMASK, &none, nullptr);
      ::signal(SIGINT, SIG_DFL);
      ::signal(SIGTERM, SIG_DFL);
      ::execv(argv[0], argv.data());
      const char msg[] = "gouge sweep: cannot execute the gouge binary\n";
      ssize_t ignored = ::write(2, msg, sizeof msg - 1);
      (void)ignored;
      ::_exit(127);
    }
    rec.pid = pid;
    rec.wall_seconds = prior;
    write_status(c, rec);
    running.push_back(Running{c.index, pid, fd, mono_now(), rec});
    running.back().rec.wall_seconds = prior;
    std::cout << prefix() << "[" << c.index << "] " << c.name << ": " << (act == Action::Resume ? "resuming" : "started")
              << " (pid " << pid << ", log " << logp << ")\n";
    std::cout.flush();
    return true;
  }

  void note_finished_skip(const Case& c, const Status& st) {
    ++finished_;
    std::cout << prefix() << "[" << c.index << "] " << c.name << ": finished before; skipped\n";
    const auto& was = st.case_command.empty() ? st.command : st.case_command;
    if (st.readable && !was.empty() && fingerprint(was) != fingerprint(command(c, false)))
      std::cout << prefix() << "    note: it finished with a different command (was the sweep file changed?); remove "
                << status_path(c) << " to run it again\n";
  }

  void finish(const Case& c, Running& r, int wstatus) {
    Record& rec = r.rec;
    rec.ended = epoch_now();
    rec.wall_seconds += mono_now() - r.t0;
    rec.pid = r.pid;
    int code = 0;
    if (WIFEXITED(wstatus)) code = WEXITSTATUS(wstatus);
    else if (WIFSIGNALED(wstatus)) {
      code = 128 + WTERMSIG(wstatus);
      rec.signal = WTERMSIG(wstatus);
    }
    rec.exit_code = code;
    std::error_code ec;
    bool interrupted = code == 128 + SIGINT || code == 128 + SIGTERM;
    if (code == 0 && fs::exists(h5(c), ec)) rec.state = "finished";
    else if (interrupted) rec.state = "interrupted";
    else rec.state = "failed";
    if (!interrupted && !rec.signal && code > 128) rec.signal = code - 128;
    write_status(c, rec);
    write_index();
    ::close(r.log_fd);  // releases the claim (the child is gone)
    std::cout << prefix() << "[" << c.index << "] " << c.name << ": " << rec.state << " (exit " << code << ", "
              << fmt_num(rec.wall_seconds, "%.1f") << " s)";
    if (rec.state == "finished") ++finished_;
    else if (rec.state == "interrupted") std::cout << "; checkpoint " << (fs::exists(ckpt(c), ec) ? ckpt(c) : std::string("none"));
    else {
      ++failed_;
      std::cout << ": " << log_tail(log(c)) << "\n    log: " << log(c);
    }
    std::cout << "\n";
    std::cout.flush();
  }

  // Runs `scope` (indices into sw_.cases) with up to `jobs` children at once.
  int run(const std::vector<std::size_t>& scope, int jobs) {
    std::error_code ec;
    fs::create_directories(sw_.output_dir, ec);
    if (!fs::is_directory(sw_.output_dir, ec))
      throw InputError(sw_.output_loc, "output_dir", "cannot create the output directory '" + sw_.output_dir + "'");
    for (std::size_t i : scope) {
      const Case& c = sw_.cases[i];
      if (!fs::exists(status_path(c), ec)) {
        Record rec;
        rec.state = "pending";
        rec.command = command(c, false);
        write_status(c, rec, true);  // never over a status another sweep process just wrote
      }
    }
    write_index();

    struct sigaction sa {};
    sa.sa_handler = on_sweep_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    ::sigaction(SIGINT, &sa, nullptr);
    ::sigaction(SIGTERM, &sa, nullptr);

    std::vector<Running> running;
    std::size_t next = 0;
    int forwarded = 0;
    while (true) {
      bool stop = g_signal.load() != 0;
      while (!stop && static_cast<int>(running.size()) < jobs && next < scope.size()) launch(sw_.cases[scope[next++]], running);
      if (stop && g_signal_count.load() > forwarded) {
        forwarded = g_signal_count.load();
        if (!running.empty())
          std::cout << prefix() << "signal " << g_signal.load() << ": stopping " << running.size()
                    << " running case(s); they write checkpoints\n";
        for (const auto& r : running) ::kill(r.pid, SIGTERM);
        std::cout.flush();
      }
      for (std::size_t k = 0; k < running.size();) {
        int ws = 0;
        pid_t got = ::waitpid(running[k].pid, &ws, WNOHANG);
        if (got == running[k].pid) {
          finish(sw_.cases[running[k].index], running[k], ws);
          running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
        } else {
          ++k;
        }
      }
      if (running.empty() && (stop || next >= scope.size())) break;
      timespec ts{0, 50 * 1000 * 1000};
      ::nanosleep(&ts, nullptr);
    }
    write_index();
    std::size_t not_started = scope.size() - next;
    std::cout << prefix() << "sweep " << sw_.path << ": " << finished_ << " of " << scope.size() << " case(s) finished";
    if (failed_) std::cout << ", " << failed_ << " failed";
    if (busy_) std::cout << ", " << busy_ << " busy elsewhere";
    if (g_signal.load()) std::cout << "; stopped by signal " << g_signal.load() << " (" << not_started << " not started); run the same command again to resume";
    std::cout << "\n" << prefix() << "index " << sw_.output_dir << "/index.csv\n";
    std::cout.flush();
    if (g_signal.load()) return 128 + g_signal.load();
    return finished_ == scope.size() ? cli::kOk : cli::kFailed;
  }

 private:
  const Sweep& sw_;
  int rank_, ranks_;
  std::string host_;
  std::string exe_;
  std::size_t finished_ = 0, failed_ = 0, busy_ = 0;
  bool warned_lock_ = false;
};

// ---------------------------------------------------------------------------
// Checking the cases in-process before starting any, so a bad key or value
// is reported against the sweep file, not found in N logs.

void check_cases(const Sweep& sw, const Runner& r, const std::vector<std::size_t>& scope) {
  PluginManager pm;
  for (std::size_t i : scope) {
    const Case& c = sw.cases[i];
    std::vector<const Setting*> all;
    for (const auto& s : sw.common) all.push_back(&s);
    for (const auto& s : c.settings) all.push_back(&s);
    LoadOptions o;
    for (const auto* s : all) o.overrides.push_back(s->assignment);
    // --set options given through `args:` take part too (after the sets, as in the command).
    for (const auto* list : {&sw.args, &c.args})
      for (std::size_t k = 0; k < list->size(); ++k) {
        const std::string& a = (*list)[k];
        if (a == "--set" && k + 1 < list->size()) o.overrides.push_back((*list)[++k]);
        else if (a.rfind("--set=", 0) == 0) o.overrides.push_back(a.substr(6));
      }
    o.overrides.push_back("output.checkpoint=" + r.ckpt(c));
    o.output = r.h5(c);
    o.threads = sw.threads;
    const std::string in_case = "case " + std::to_string(c.index) + " '" + c.name + "': ";
    try {
      Simulation sim(sw.scene, o, pm);
    } catch (const InputError& e) {
      for (const auto* s : all)
        if (e.loc().file == "command line --set " + s->assignment)
          throw InputError(s->loc, s->key, in_case + (e.key().empty() ? "" : "'" + e.key() + "': ") + e.message());
      throw InputError(e.loc(), e.key(), e.message() + " (in " + in_case.substr(0, in_case.size() - 2) + " of " + sw.path + ")");
    } catch (const Error& e) {
      throw InputError(sw.scene_loc, "scene", in_case + e.what());
    }
  }
}

// ---------------------------------------------------------------------------

struct Options {
  std::string file;
  int jobs = 1;
  bool jobs_given = false;
  bool mpi = false;
  bool slurm = false;
  std::string slurm_file;
  std::optional<std::size_t> one_case;
  std::string case_text;
  std::vector<std::string> only;  // case-name patterns (fnmatch); empty: every case
  bool list = false;
  bool dry_run = false;
  bool no_check = false;
};

const char* kSweepUsage =
    "usage: gouge sweep SWEEP.yaml [-j N] [--mpi] [--slurm [FILE]] [--case K] [--only PATTERN ...] [--list] [--dry-run]\n"
    "                  [--no-check]\n"
    "  -j N          run up to N cases at once (default 1)\n"
    "  --mpi         under mpirun: rank r of K runs the cases i with i % K == r\n"
    "  --slurm [F]   write a Slurm job-array script (default OUTDIR/sweep.slurm); does not submit\n"
    "  --case K      run case K only (0-based), as a Slurm array task does\n"
    "  --only P      run only the cases whose names match the shell pattern P (may be repeated: any of them)\n"
    "  --list        print the cases, their parameters and status\n"
    "  --dry-run     print what would be run (or the Slurm script), run nothing\n"
    "  --no-check    do not load each case's scene before starting\n"
    "Exit status: 0 every case finished, 1 a case failed or is not finished, 2 bad input,\n"
    "128+N stopped by signal N (running cases checkpointed; run again to resume). See docs/sweeps.md.\n";

[[noreturn]] void cmdline_error(const std::string& key, const std::string& msg) {
  throw InputError(SourceLoc{"command line", 0, 0}, key, msg);
}

long parse_count(const std::string& key, const std::string& v, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end || errno || n < lo || n > hi)
    cmdline_error(key, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" + v + "'");
  return n;
}

Options parse_options(int argc, char** argv) {
  Options o;
  std::vector<std::string> pos;
  bool slurm_took_positional = false;
  for (int i = 0; i < argc; ++i) {
    std::string s = argv[i];
    auto value = [&](const std::string& opt) -> std::string {
      if (i + 1 >= argc) cmdline_error(opt, "needs a value");
      return argv[++i];
    };
    if (s == "-j" || s == "--jobs") {
      o.jobs = static_cast<int>(parse_count("-j", value("-j"), 1, 1024));
      o.jobs_given = true;
    } else if (s.rfind("--jobs=", 0) == 0) {
      o.jobs = static_cast<int>(parse_count("-j", s.substr(7), 1, 1024));
      o.jobs_given = true;
    } else if (s.size() > 2 && s.rfind("-j", 0) == 0) {
      o.jobs = static_cast<int>(parse_count("-j", s.substr(2), 1, 1024));
      o.jobs_given = true;
    } else if (s == "--mpi") {
      o.mpi = true;
    } else if (s == "--slurm") {
      o.slurm = true;
      if (i + 1 < argc && argv[i + 1][0] != '-') {
        o.slurm_file = argv[++i];
        slurm_took_positional = pos.empty();
      }
    } else if (s.rfind("--slurm=", 0) == 0) {
      o.slurm = true;
      o.slurm_file = s.substr(8);
      if (o.slurm_file.empty()) cmdline_error("--slurm", "needs a file name after '='");
    } else if (s == "--case" || s.rfind("--case=", 0) == 0) {
      o.case_text = s == "--case" ? value("--case") : s.substr(7);
      o.one_case = static_cast<std::size_t>(parse_count("--case", o.case_text, 0, 1L << 40));
    } else if (s == "--only" || s.rfind("--only=", 0) == 0) {
      o.only.push_back(s == "--only" ? value("--only") : s.substr(7));
      if (o.only.back().empty()) cmdline_error("--only", "needs a case-name pattern");
    } else if (s == "--list") {
      o.list = true;
    } else if (s == "--dry-run" || s == "-n") {
      o.dry_run = true;
    } else if (s == "--no-check") {
      o.no_check = true;
    } else if (s == "--help" || s == "-h") {
      std::fputs(kSweepUsage, stdout);
      std::exit(cli::kOk);
    } else if (s.size() > 1 && s[0] == '-') {
      cmdline_error(s, "unknown option of `gouge sweep`\n" + std::string(kSweepUsage));
    } else {
      pos.push_back(s);
    }
  }
  // `gouge sweep --slurm SWEEP.yaml`: the word after --slurm was the sweep file.
  if (pos.empty() && slurm_took_positional) {
    pos.push_back(o.slurm_file);
    o.slurm_file.clear();
  }
  if (pos.size() != 1)
    cmdline_error("", pos.empty() ? "`gouge sweep` needs a sweep file\n" + std::string(kSweepUsage)
                                  : "`gouge sweep` takes one sweep file, got " + std::to_string(pos.size()));
  o.file = pos[0];
  if (o.mpi && o.one_case) cmdline_error("--mpi", "cannot be combined with --case");
  if (o.mpi && o.slurm) cmdline_error("--mpi", "cannot be combined with --slurm");
  if (o.slurm && o.one_case) cmdline_error("--slurm", "cannot be combined with --case (the script runs every case)");
  if (!o.only.empty() && o.one_case) cmdline_error("--only", "cannot be combined with --case");
  if (!o.only.empty() && o.slurm) cmdline_error("--only", "cannot be combined with --slurm (the script runs every case)");
  if (o.list && o.slurm) cmdline_error("--list", "cannot be combined with --slurm");
  return o;
}

// Rank and size from the environment mpirun (Open MPI, MPICH/PMI) or srun sets.
bool mpi_rank(int& rank, int& size, std::string& from) {
  const char* pairs[][2] = {{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                            {"PMI_RANK", "PMI_SIZE"},
                            {"PMIX_RANK", "PMIX_SIZE"},
                            {"SLURM_PROCID", "SLURM_NTASKS"}};
  for (auto& p : pairs) {
    const char* r = std::getenv(p[0]);
    const char* s = std::getenv(p[1]);
    if (!r || !s || !*r || !*s) continue;
    char* e1 = nullptr;
    char* e2 = nullptr;
    long rv = std::strtol(r, &e1, 10), sv = std::strtol(s, &e2, 10);
    if (*e1 || *e2 || sv < 1 || rv < 0 || rv >= sv)
      cmdline_error("--mpi", std::string("bad rank/size in the environment: ") + p[0] + "=" + r + ", " + p[1] + "=" + s);
    rank = static_cast<int>(rv);
    size = static_cast<int>(sv);
    from = p[0];
    return true;
  }
  return false;
}

std::string last_progress(const std::string& log) {
  std::string t = read_file(log);
  if (t.size() > 4096) t = t.substr(t.size() - 4096);
  auto p = t.rfind("progress ");
  if (p == std::string::npos) return "";
  auto e = t.find('%', p);
  if (e == std::string::npos) return "";
  std::string v = t.substr(p + 9, e - p - 9);
  v.erase(0, v.find_first_not_of(' '));
  return v + "%";
}

void print_list(const Sweep& sw, const Runner& r, const std::vector<std::size_t>& scope) {
  std::cout << "sweep " << sw.path << ": " << sw.cases.size() << " case(s) of " << sw.scene << "\noutput " << sw.output_dir
            << "  (threads " << sw.threads << " per case)\n";
  if (!sw.common.empty()) {
    std::cout << "common:";
    for (const auto& s : sw.common) std::cout << " " << s.assignment;
    std::cout << "\n";
  }
  std::size_t w = 4;
  for (std::size_t i : scope) w = std::max(w, sw.cases[i].name.size());
  std::printf("%5s  %-*s  %-11s %4s %9s  %s\n", "#", static_cast<int>(w), "case", "status", "exit", "wall_s", "parameters");
  std::fflush(stdout);
  for (std::size_t i : scope) {
    const Case& c = sw.cases[i];
    Status st = r.read_status(c);
    std::string state = st.state;
    if (state == "running") {
      if (r.busy(c)) {
        std::string pr = last_progress(r.log(c));
        if (!pr.empty()) state += " " + pr;
      } else {
        state = "stale";  // says running, but no process holds it: the sweep was killed
      }
    }
    std::string params;
    for (const auto& s : c.settings) params += (params.empty() ? "" : " ") + s.assignment;
    for (const auto& a : c.args) params += " " + shell_quote(a);
    std::printf("%5zu  %-*s  %-11s %4s %9s  %s\n", c.index, static_cast<int>(w), c.name.c_str(), state.c_str(),
                st.exit_code ? std::to_string(*st.exit_code).c_str() : "-",
                st.readable && st.state != "pending" ? fmt_num(st.wall_seconds, "%.1f").c_str() : "-", params.c_str());
  }
  std::fflush(stdout);
}

std::string slurm_script(const Sweep& sw, const Runner& r) {
  std::string cwd = fs::current_path().string();
  std::string job = "gouge-" + sanitize(fs::path(sw.path).stem().string(), true);
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# Slurm job array of the gouge sweep " << sw.abs_path << ":\n"
    << "# " << sw.cases.size() << " case(s), one per array task (task K runs case K; `gouge sweep --list` shows them).\n"
    << "# Written by `gouge sweep --slurm`; submit with: sbatch <this file>\n"
    << "# Submitting again runs only what is not finished: finished cases are skipped,\n"
    << "# interrupted ones resume from their checkpoints, failed ones start again.\n"
    << "#SBATCH --job-name=" << job << "\n"
    << "#SBATCH --array=0-" << (sw.cases.size() - 1) << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << sw.threads << "\n"
    << "#SBATCH --output=" << sw.output_dir << "/slurm-%A_%a.out\n"
    << "#SBATCH --signal=B:TERM@120\n";
  for (const auto& s : sw.sbatch) o << "#SBATCH " << s << "\n";
  o << "\nset -e\ncd " << shell_quote(cwd) << "\n"
    << "exec " << shell_quote(r.exe()) << " sweep " << shell_quote(sw.abs_path) << " --case $SLURM_ARRAY_TASK_ID\n";
  return o.str();
}

}  // namespace
}  // namespace gouge::sweep

namespace gouge::cli {

int cmd_sweep(int argc, char** argv) {
  using namespace gouge::sweep;
  try {
    Options o = parse_options(argc, argv);
    Sweep sw = load(o.file);
    int rank = 0, ranks = 1;
    std::string from;
    if (o.mpi && !mpi_rank(rank, ranks, from))
      cmdline_error("--mpi", "no MPI rank in the environment (OMPI_COMM_WORLD_RANK, PMI_RANK, PMIX_RANK or SLURM_PROCID); "
                             "start it as `mpirun -np K gouge sweep " + o.file + " --mpi`, or drop --mpi");
    if (o.one_case && *o.one_case >= sw.cases.size())
      cmdline_error("--case", "case " + o.case_text + " does not exist: the sweep has " + std::to_string(sw.cases.size()) +
                                  " case(s), 0 to " + std::to_string(sw.cases.size() - 1));
    Runner runner(sw, rank, ranks);

    auto selected = [&](const std::string& name) {
      if (o.only.empty()) return true;
      for (const std::string& p : o.only)
        if (fnmatch(p.c_str(), name.c_str(), 0) == 0) return true;
      return false;
    };
    for (const std::string& p : o.only) {
      bool any = false;
      for (const Case& c : sw.cases) any = any || fnmatch(p.c_str(), c.name.c_str(), 0) == 0;
      if (!any) cmdline_error("--only", "no case of " + o.file + " is named like '" + p + "' (`gouge sweep " + o.file +
                                            " --list` shows the names)");
    }
    std::vector<std::size_t> scope;
    for (std::size_t i = 0; i < sw.cases.size(); ++i) {
      if (o.one_case && i != *o.one_case) continue;
      if (!selected(sw.cases[i].name)) continue;
      if (o.mpi && static_cast<int>(i % static_cast<std::size_t>(ranks)) != rank) continue;
      scope.push_back(i);
    }

    if (o.list) {
      print_list(sw, runner, scope);
      return kOk;
    }
    if (o.slurm) {
      if (!o.no_check) check_cases(sw, runner, scope);
      std::string text = slurm_script(sw, runner);
      if (o.dry_run) {
        std::cout << text;
        return kOk;
      }
      std::string path = o.slurm_file.empty() ? sw.output_dir + "/sweep.slurm" : o.slurm_file;
      std::error_code ec;
      fs::create_directories(sw.output_dir, ec);
      if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path(), ec);
      write_atomic(path, text);
      ::chmod(path.c_str(), 0755);
      std::cout << "wrote " << path << ": a job array of " << sw.cases.size() << " task(s), " << sw.threads
                << " CPU(s) each\nsubmit with: sbatch " << path << "\n";
      return kOk;
    }

    // The cases to start, in order, and what would be done to each.
    if (o.dry_run) {
      if (!o.no_check) check_cases(sw, runner, scope);
      for (std::size_t i : scope) {
        const Case& c = sw.cases[i];
        Status st = runner.read_status(c);
        if (runner.busy(c)) {
          std::cout << "# [" << c.index << "] " << c.name << ": busy (another process is running it)\n";
          continue;
        }
        Action a = runner.decide(c, st);
        std::cout << "# [" << c.index << "] " << c.name << ": " << to_string(a)
                  << (a == Action::Skip ? " (finished)" : a == Action::Adopt ? " (finished; the status file is updated when run)"
                      : a == Action::Resume ? " (from its checkpoint)" : "") << "\n";
        if (a == Action::Skip || a == Action::Adopt) continue;
        std::string line;
        for (const auto& x : runner.command(c, a == Action::Resume)) line += (line.empty() ? "" : " ") + shell_quote(x);
        std::cout << line << " >" << (a == Action::Resume ? ">" : "") << " " << shell_quote(runner.log(c)) << " 2>&1\n";
      }
      return kOk;
    }

    std::vector<std::size_t> to_check;
    for (std::size_t i : scope)
      if (Action a = runner.decide(sw.cases[i], runner.read_status(sw.cases[i])); a == Action::Resume || a == Action::Fresh)
        to_check.push_back(i);
    if (!o.no_check) check_cases(sw, runner, to_check);
    int jobs = o.jobs;
    unsigned hw = std::thread::hardware_concurrency();
    if (hw > 0 && static_cast<unsigned>(jobs * sw.threads) > hw)
      std::cout << "note: " << jobs << " case(s) at once x " << sw.threads << " thread(s) = " << jobs * sw.threads
                << " threads on " << hw << " cores\n";
    std::cout << (ranks > 1 ? "[rank " + std::to_string(rank) + "/" + std::to_string(ranks) + "] " : "") << "sweep " << sw.path
              << ": " << scope.size() << " of " << sw.cases.size() << " case(s) here, " << scope.size() - to_check.size()
              << " finished before; output " << sw.output_dir << "\n";
    std::cout.flush();
    return runner.run(scope, jobs);
  } catch (const InputError& e) {
    std::fprintf(stderr, "gouge: error: %s\n", e.what());
    return kBadInput;
  } catch (const Error& e) {
    std::fprintf(stderr, "gouge: error: %s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gouge: internal error: %s\n", e.what());
    return kFailed;
  }
}

}  // namespace gouge::cli
