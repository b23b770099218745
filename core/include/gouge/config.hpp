// The scene file as a tree that remembers where every value was written.
// yaml-cpp parses; we copy into ConfigNode so each node keeps its file, line
// and column through include/override merging and command-line --set, and so
// errors can always point at the exact place to fix.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gouge/error.hpp"

namespace gouge {

class ConfigNode {
 public:
  enum class Kind { Null, Scalar, Sequence, Map };

  // Declared here, defaulted below where Entry is complete: clang (14) with
  // C++20's constexpr std::vector instantiates a vector's destructor at an
  // in-class default, and Entry holds a ConfigNode.
  ConfigNode();
  ~ConfigNode();
  ConfigNode(const ConfigNode&);
  ConfigNode(ConfigNode&&) noexcept;
  ConfigNode& operator=(const ConfigNode&);
  ConfigNode& operator=(ConfigNode&&) noexcept;
  static ConfigNode scalar(std::string text, SourceLoc loc);
  static ConfigNode null(SourceLoc loc);
  static ConfigNode sequence(SourceLoc loc);
  static ConfigNode map(SourceLoc loc);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::Null; }
  bool is_scalar() const { return kind_ == Kind::Scalar; }
  bool is_sequence() const { return kind_ == Kind::Sequence; }
  bool is_map() const { return kind_ == Kind::Map; }
  const SourceLoc& loc() const { return loc_; }
  const char* kind_name() const;

  // Scalar
  const std::string& text() const { return text_; }

  // Sequence
  const std::vector<ConfigNode>& items() const { return items_; }
  std::vector<ConfigNode>& items() { return items_; }
  void push_back(ConfigNode n) { items_.push_back(std::move(n)); }

  // Map: insertion-ordered; keys carry their own location.
  struct Entry;  // defined below: it holds a ConfigNode
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<Entry>& entries() { return entries_; }
  const ConfigNode* find(const std::string& key) const;
  ConfigNode* find(const std::string& key);
  const Entry* find_entry(const std::string& key) const;
  // Inserts or replaces.
  void set(const std::string& key, SourceLoc key_loc, ConfigNode value);
  bool erase(const std::string& key);

  // YAML text of this subtree (used to store the resolved scene in outputs).
  std::string to_yaml() const;

 private:
  Kind kind_ = Kind::Null;
  SourceLoc loc_;
  std::string text_;
  std::vector<ConfigNode> items_;
  std::vector<Entry> entries_;
};

struct ConfigNode::Entry {
  std::string key;
  SourceLoc key_loc;
  ConfigNode value;
};

inline ConfigNode::ConfigNode() = default;
inline ConfigNode::~ConfigNode() = default;
inline ConfigNode::ConfigNode(const ConfigNode&) = default;
inline ConfigNode::ConfigNode(ConfigNode&&) noexcept = default;
inline ConfigNode& ConfigNode::operator=(const ConfigNode&) = default;
inline ConfigNode& ConfigNode::operator=(ConfigNode&&) noexcept = default;

// Parses YAML text; `origin` names it in errors (a file path, "--set ...").
ConfigNode parse_yaml(const std::string& text, const std::string& origin);

// A loaded scene file with its includes resolved.
struct SceneSource {
  ConfigNode root;            // merged tree
  std::string path;           // the top-level file
  std::vector<std::pair<std::string, std::string>> files;  // every file read: path, text
};

// Loads a scene file. A top-level `include: base.yaml` (or a list) is loaded
// first, relative to the including file, and this file's keys override it:
// maps merge key by key, anything else is replaced. Include cycles are errors.
SceneSource load_scene_file(const std::string& path);

// Recursively merges `over` onto `base` (maps merge; other kinds replace; an
// explicit null removes the key from `base`).
void merge_into(ConfigNode& base, const ConfigNode& over);

// Applies a command-line override "a.b.c=value". The value is parsed as YAML
// (so "[1 mm, 2 mm]" works). In a sequence, a path segment selects the item
// whose `label` (or else `type`) equals it, or an index.
void apply_override(ConfigNode& root, const std::string& assignment);

// Sets the value at a key path "a.b.c" (the same path rules as apply_override).
void set_path(ConfigNode& root, const std::string& path, const ConfigNode& value, const SourceLoc& where);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
// The candidate nearest to `word`, or "" if none is plausibly a misspelling.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace gouge
