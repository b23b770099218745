#include "gouge/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace gouge {
namespace fs = std::filesystem;

ConfigNode ConfigNode::scalar(std::string text, SourceLoc loc) {
  ConfigNode n;
  n.kind_ = Kind::Scalar;
  n.text_ = std::move(text);
  n.loc_ = std::move(loc);
  return n;
}
ConfigNode ConfigNode::null(SourceLoc loc) {
  ConfigNode n;
  n.loc_ = std::move(loc);
  return n;
}
ConfigNode ConfigNode::sequence(SourceLoc loc) {
  ConfigNode n;
  n.kind_ = Kind::Sequence;
  n.loc_ = std::move(loc);
  return n;
}
ConfigNode ConfigNode::map(SourceLoc loc) {
  ConfigNode n;
  n.kind_ = Kind::Map;
  n.loc_ = std::move(loc);
  return n;
}

const char* ConfigNode::kind_name() const {
  switch (kind_) {
    case Kind::Null: return "nothing";
    case Kind::Scalar: return "a single value";
    case Kind::Sequence: return "a list";
    case Kind::Map: return "a mapping";
  }
  return "?";
}

const ConfigNode::Entry* ConfigNode::find_entry(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}
const ConfigNode* ConfigNode::find(const std::string& key) const {
  const Entry* e = find_entry(key);
  return e ? &e->value : nullptr;
}
ConfigNode* ConfigNode::find(const std::string& key) {
  for (Entry& e : entries_)
    if (e.key == key) return &e.value;
  return nullptr;
}
void ConfigNode::set(const std::string& key, SourceLoc key_loc, ConfigNode value) {
  if (kind_ != Kind::Map) {
    kind_ = Kind::Map;
    items_.clear();
    text_.clear();
  }
  for (Entry& e : entries_) {
    if (e.key == key) {
      e.key_loc = std::move(key_loc);
      e.value = std::move(value);
      return;
    }
  }
  entries_.push_back(Entry{key, std::move(key_loc), std::move(value)});
}
bool ConfigNode::erase(const std::string& key) {
  auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
  if (it == entries_.end()) return false;
  entries_.erase(it);
  return true;
}

namespace {

void emit(YAML::Emitter& out, const ConfigNode& n) {
  switch (n.kind()) {
    case ConfigNode::Kind::Null: out << YAML::Null; break;
    case ConfigNode::Kind::Scalar: out << n.text(); break;
    case ConfigNode::Kind::Sequence:
      out << YAML::BeginSeq;
      for (const auto& c : n.items()) emit(out, c);
      out << YAML::EndSeq;
      break;
    case ConfigNode::Kind::Map:
      out << YAML::BeginMap;
      for (const auto& e : n.entries()) {
        out << YAML::Key << e.key << YAML::Value;
        emit(out, e.value);
      }
      out << YAML::EndMap;
      break;
  }
}

SourceLoc loc_of(const YAML::Mark& m, const std::string& origin) {
  SourceLoc l;
  l.file = origin;
  if (m.line >= 0) {
    l.line = m.line + 1;
    l.column = m.column + 1;
  }
  return l;
}

// yaml-cpp shares an aliased node instead of copying it, but the conversion
// below copies: ten aliases of ten aliases, nine levels deep, are a few lines
// that expand to 1e9 nodes. The budget bounds the expanded size (a scene is
// thousands of nodes; large particle lists belong in a packing file).
constexpr std::size_t kMaxYamlNodes = 2'000'000;

ConfigNode convert(const YAML::Node& y, const std::string& origin, std::size_t& budget) {
  SourceLoc loc = loc_of(y.Mark(), origin);
  if (budget == 0)
    throw InputError(loc, "", "the YAML expands to more than " + std::to_string(kMaxYamlNodes) +
                                  " nodes (aliases of aliases?); put large particle lists in a packing file (type: text_file)");
  --budget;
  switch (y.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null: return ConfigNode::null(loc);
    case YAML::NodeType::Scalar: return ConfigNode::scalar(y.Scalar(), loc);
    case YAML::NodeType::Sequence: {
      ConfigNode n = ConfigNode::sequence(loc);
      for (const auto& c : y) n.push_back(convert(c, origin, budget));
      return n;
    }
    case YAML::NodeType::Map: {
      ConfigNode n = ConfigNode::map(loc);
      for (const auto& kv : y) {
        SourceLoc kl = loc_of(kv.first.Mark(), origin);
        if (!kv.first.IsScalar()) throw InputError(kl, "", "a mapping key must be a plain name");
        std::string key = kv.first.Scalar();
        if (n.find_entry(key)) {
          throw InputError(kl, key, "key appears twice in the same mapping (first at line " +
                                        std::to_string(n.find_entry(key)->key_loc.line) + ")");
        }
        n.set(key, kl, convert(kv.second, origin, budget));
      }
      return n;
    }
  }
  return ConfigNode{};
}

std::string read_file(const std::string& path, const SourceLoc& from) {
  // A directory opens as an empty stream: say what it is instead of
  // reporting the keys an empty scene lacks.
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw InputError(from, "", "'" + path + "' is " + (fs::is_directory(path, ec) ? "a directory" : "not a regular file") +
                                   ", not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(from, "", "cannot open scene file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void load_recursive(const std::string& path, const SourceLoc& from, std::vector<std::string>& stack,
                    SceneSource& src, ConfigNode& out) {
  std::string canon = fs::weakly_canonical(fs::path(path)).string();
  if (std::find(stack.begin(), stack.end(), canon) != stack.end())
    throw InputError(from, "include", "include cycle: '" + path + "' is already being loaded");
  stack.push_back(canon);
  std::string text = read_file(path, from);
  src.files.emplace_back(path, text);
  ConfigNode here = parse_yaml(text, path);
  if (here.is_null()) {
    // An empty included file adds nothing; an empty scene is a mistake (a
    // wrong file, or one truncated by a failed copy) better named as such.
    if (stack.size() == 1)
      throw InputError(SourceLoc{path, 1, 1}, "", "the scene file is empty (no keys; a scene needs at least particles and engines)");
    here = ConfigNode::map(SourceLoc{path, 1, 1});
  }
  if (!here.is_map()) throw InputError(here.loc(), "", "a scene file must be a mapping of keys to values");

  ConfigNode merged = ConfigNode::map(here.loc());
  if (const ConfigNode::Entry* inc = here.find_entry("include")) {
    std::vector<const ConfigNode*> incs;
    if (inc->value.is_scalar())
      incs.push_back(&inc->value);
    else if (inc->value.is_sequence())
      for (const auto& i : inc->value.items()) incs.push_back(&i);
    else
      throw InputError(inc->key_loc, "include", "expected a file name or a list of file names");
    fs::path dir = fs::path(path).parent_path();
    for (const ConfigNode* i : incs) {
      if (!i->is_scalar() || i->text().empty())
        throw InputError(i->loc(), "include", "expected a file name");
      fs::path p = fs::path(i->text());
      if (p.is_relative()) p = dir / p;
      ConfigNode base = ConfigNode::map(i->loc());
      load_recursive(p.string(), i->loc(), stack, src, base);
      merge_into(merged, base);
    }
    here.erase("include");
  }
  // `set:` applies key-path overrides after the includes, like --set, so a
  // scene can change one engine parameter of its base without repeating the
  // engine list.
  ConfigNode sets;
  if (const ConfigNode::Entry* st = here.find_entry("set")) {
    if (!st->value.is_map()) throw InputError(st->key_loc, "set", "expected a mapping of key paths to values");
    sets = st->value;
    here.erase("set");
  }
  merge_into(merged, here);
  if (sets.is_map())
    for (const auto& e : sets.entries()) set_path(merged, e.key, e.value, e.key_loc);
  out = std::move(merged);
  stack.pop_back();
}

}  // namespace

std::string ConfigNode::to_yaml() const {
  YAML::Emitter out;
  emit(out, *this);
  return out.c_str();
}

ConfigNode parse_yaml(const std::string& text, const std::string& origin) {
  YAML::Node y;
  try {
    y = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(loc_of(e.mark, origin), "", "YAML syntax error: " + e.msg);
  }
  std::size_t budget = kMaxYamlNodes;
  return convert(y, origin, budget);
}

SceneSource load_scene_file(const std::string& path) {
  SceneSource src;
  src.path = path;
  std::vector<std::string> stack;
  load_recursive(path, SourceLoc{"command line", 0, 0}, stack, src, src.root);
  return src;
}

void merge_into(ConfigNode& base, const ConfigNode& over) {
  if (base.is_map() && over.is_map()) {
    for (const auto& e : over.entries()) {
      ConfigNode* b = base.find(e.key);
      // An explicit null removes an inherited key ("key: null" or "key: ~").
      if (e.value.is_null() && b) {
        base.erase(e.key);
        continue;
      }
      if (b && b->is_map() && e.value.is_map())
        merge_into(*b, e.value);
      else
        base.set(e.key, e.key_loc, e.value);
    }
    return;
  }
  base = over;
}

// A --set value has no line or column in any file: give every node the
// command-line origin (line 0), so nothing treats it as a scene file (a Path
// would otherwise be resolved against the text "command line --set ...").
static ConfigNode at_origin(const ConfigNode& n, const SourceLoc& where) {
  switch (n.kind()) {
    case ConfigNode::Kind::Null: return ConfigNode::null(where);
    case ConfigNode::Kind::Scalar: return ConfigNode::scalar(n.text(), where);
    case ConfigNode::Kind::Sequence: {
      ConfigNode out = ConfigNode::sequence(where);
      for (const auto& c : n.items()) out.push_back(at_origin(c, where));
      return out;
    }
    case ConfigNode::Kind::Map: {
      ConfigNode out = ConfigNode::map(where);
      for (const auto& e : n.entries()) out.set(e.key, where, at_origin(e.value, where));
      return out;
    }
  }
  return ConfigNode::null(where);
}

void apply_override(ConfigNode& root, const std::string& assignment) {
  SourceLoc where{"command line --set " + assignment, 0, 0};
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(where, "", "expected --set key.path=value");
  std::string path = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  ConfigNode v = at_origin(parse_yaml(value, where.file), where);
  // "key=" sets an empty value; "key=null" (or ~) removes the key.
  if (v.is_null() && value.find_first_not_of(" \t") == std::string::npos) v = ConfigNode::scalar("", where);
  set_path(root, path, v, where);
}

void set_path(ConfigNode& root, const std::string& path, const ConfigNode& v, const SourceLoc& where) {
  if (path.empty()) throw InputError(where, path, "empty key path");
  // getline drops a trailing empty segment, so "box.=1" would silently set box.
  if (path.back() == '.') throw InputError(where, path, "empty segment in key path");
  std::vector<std::string> segs;
  std::stringstream ss(path);
  for (std::string s; std::getline(ss, s, '.');) {
    if (s.empty()) throw InputError(where, path, "empty segment in key path");
    segs.push_back(s);
  }
  ConfigNode* cur = &root;
  std::string walked;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const std::string& seg = segs[i];
    bool last = i + 1 == segs.size();
    walked += (walked.empty() ? "" : ".") + seg;
    if (cur->is_sequence()) {
      ConfigNode* hit = nullptr;
      for (auto& item : cur->items()) {
        if (!item.is_map()) continue;
        const ConfigNode* lab = item.find("label");
        const ConfigNode* typ = item.find("type");
        if ((lab && lab->text() == seg) || (!lab && typ && typ->text() == seg)) {
          if (hit) throw InputError(where, walked, "more than one item matches '" + seg + "'; give them labels");
          hit = &item;
        }
      }
      if (!hit) {
        char* end = nullptr;
        unsigned long idx = std::strtoul(seg.c_str(), &end, 10);
        if (end && *end == 0 && idx < cur->items().size()) hit = &cur->items()[idx];
      }
      if (!hit) throw InputError(where, walked, "no list item has label or type '" + seg + "'");
      if (last) {
        *hit = v;
        return;
      }
      cur = hit;
      continue;
    }
    if (!cur->is_map()) {
      if (cur->is_null()) {
        *cur = ConfigNode::map(where);
      } else {
        throw InputError(where, walked, "cannot set a key inside " + std::string(cur->kind_name()));
      }
    }
    ConfigNode* next = cur->find(seg);
    if (last) {
      if (v.is_null())
        cur->erase(seg);  // null removes the key: the declared default applies again
      else
        cur->set(seg, where, v);
      return;
    }
    if (!next) {
      cur->set(seg, where, ConfigNode::map(where));
      next = cur->find(seg);
    }
    cur = next;
  }
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    std::size_t d = edit_distance(word, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Plausible misspelling: at most a third of the word's letters differ (min 2).
  std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
  if (best_d == std::string::npos || best_d > limit) return "";
  return best;
}

}  // namespace gouge
