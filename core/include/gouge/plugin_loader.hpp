// Finds and loads plugins (dlopen) and indexes their components.
//
// Search path, in order: each directory of $GOUGE_PLUGIN_PATH, then the
// plugin directory next to the running executable (<exe>/../lib/gouge/plugins,
// which is where both the build tree and the install tree put them), then the
// configured install directory. A name with a '/' is a path to a library.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gouge/component.hpp"
#include "gouge/plugin.hpp"

namespace gouge {

struct LoadedPlugin {
  std::string name, version, summary, path;
  std::uint32_t abi_version = 0;
  std::vector<ComponentSpec> components;
};

class PluginManager {
 public:
  PluginManager();
  // Libraries stay loaded for the life of the process: components, their
  // static parameter lists and vtables live in them.
  ~PluginManager() = default;
  PluginManager(const PluginManager&) = delete;
  PluginManager& operator=(const PluginManager&) = delete;

  const std::vector<std::string>& search_path() const { return path_; }
  void set_search_path(std::vector<std::string> dirs) { path_ = std::move(dirs); }

  // Path of plugin `name` (file gouge_<name>.so), or "" if not found.
  std::string locate(const std::string& name) const;
  // Loads a plugin by name or path (idempotent). Throws Error on refusal.
  const LoadedPlugin& load(const std::string& name_or_path);
  // Every gouge_*.so on the search path (first occurrence of each name).
  std::vector<std::string> discover() const;
  // Later copies of a file name on the search path, which discover() and
  // loading by name never see: (the copy, the file used instead).
  std::vector<std::pair<std::string, std::string>> shadowed() const;

  const std::vector<std::unique_ptr<LoadedPlugin>>& loaded() const { return loaded_; }
  const ComponentSpec* find(ComponentKind kind, const std::string& name) const;
  std::vector<std::string> names(ComponentKind kind) const;

  // Reads a library's description without keeping its components indexed
  // (used by `gouge plugins` and for "provided by plugin X" hints), with the
  // checks of loading: a gouge_<name>.so must call itself <name>.
  static LoadedPlugin inspect(const std::string& path);

 private:
  std::vector<std::string> path_;
  std::vector<std::unique_ptr<LoadedPlugin>> loaded_;
};

}  // namespace gouge
