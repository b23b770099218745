#include "gouge/plugin_loader.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include "gouge/error.hpp"
#include "gouge/version.hpp"

namespace gouge {
namespace fs = std::filesystem;

namespace {

std::string exe_dir() {
  std::error_code ec;
  fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.parent_path().string();
}

std::string file_for(const std::string& name) { return "gouge_" + name + ".so"; }

// The gouge_*.so files of one search-path directory, sorted (none if it is not one).
std::vector<fs::path> plugin_files(const std::string& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::string fn = e.path().filename().string();
    if (fn.rfind("gouge_", 0) == 0 && e.path().extension() == ".so") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string abi_refusal(const std::string& path, const PluginInfo& info) {
  if (info.abi_version != kPluginAbiVersion)
    return "plugin '" + path + "' was built for gouge plugin ABI " + std::to_string(info.abi_version) +
           ", but this gouge speaks ABI " + std::to_string(kPluginAbiVersion) +
           "; refusing to load it. Rebuild the plugin against this gouge.";
  if (info.info_size != sizeof(PluginInfo) || !info.build_id || std::strcmp(info.build_id, kPluginBuildId) != 0)
    return "plugin '" + path + "' was built with an incompatible compiler ABI (" +
           std::string(info.build_id ? info.build_id : "(none)") + ", this gouge: " + kPluginBuildId +
           "); rebuild it with the same compiler";
  return "";
}

// A plugin of another gouge ABI or another C++ ABI (libstdc++'s old
// std::string, say) usually fails to bind: the core's symbols are mangled
// differently, and dlopen's "undefined symbol" hides the reason. Bound
// lazily, its description can still be read (the entry point returns
// constant data only), and the reason given.
void refuse_foreign_abi(const std::string& path, const std::string& dlopen_error) {
  if (dlopen_error.find("undefined symbol") == std::string::npos) return;
  void* lazy = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (!lazy) return;
  std::string why;
  if (void* sym = dlsym(lazy, kPluginEntryPoint))
    if (const PluginInfo* info = reinterpret_cast<const PluginInfo* (*)()>(sym)())
      why = abi_refusal(path, *info);
  dlclose(lazy);
  if (!why.empty()) throw Error(why + " (dlopen: " + dlopen_error + ")");
}

// dlopen + entry point + version checks. Returns the info and the handle.
const PluginInfo* open_checked(const std::string& path, void** handle_out) {
  // RTLD_LOCAL: plugins do not see each other's symbols; only the core is shared.
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const std::string err = dlerror();
    refuse_foreign_abi(path, err);
    throw Error("cannot load plugin '" + path + "': " + err);
  }
  void* sym = dlsym(h, kPluginEntryPoint);
  if (!sym) {
    dlclose(h);
    throw Error("'" + path + "' is not a gouge plugin: it has no '" + kPluginEntryPoint +
                "' entry point (a plugin must define it with GOUGE_PLUGIN_EXPORT; see docs/plugin-guide.md)");
  }
  auto entry = reinterpret_cast<const PluginInfo* (*)()>(sym);
  const PluginInfo* info = entry();
  if (!info) {
    dlclose(h);
    throw Error("plugin '" + path + "': its entry point returned no description");
  }
  if (std::string why = abi_refusal(path, *info); !why.empty()) {
    dlclose(h);
    throw Error(why);
  }
  if (!info->name || !*info->name || !info->register_components) {
    dlclose(h);
    throw Error("plugin '" + path + "': its description has no name or no register function");
  }
  *handle_out = h;
  return info;
}

LoadedPlugin describe(const PluginInfo* info, const std::string& path) {
  LoadedPlugin lp;
  lp.name = info->name;
  lp.version = info->version ? info->version : "";
  lp.summary = info->summary ? info->summary : "";
  lp.path = path;
  lp.abi_version = info->abi_version;
  ComponentRegistry reg;
  info->register_components(reg);
  for (auto& s : reg.specs()) {
    s.plugin = lp.name;
    lp.components.push_back(s);
  }
  return lp;
}

}  // namespace

PluginManager::PluginManager() {
  if (const char* env = std::getenv("GOUGE_PLUGIN_PATH")) {
    std::string s(env);
    std::size_t start = 0;
    while (start <= s.size()) {
      std::size_t colon = s.find(':', start);
      std::string dir = s.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      if (!dir.empty()) path_.push_back(dir);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  std::string ed = exe_dir();
  if (!ed.empty()) path_.push_back((fs::path(ed) / ".." / GOUGE_PLUGIN_SUBDIR).lexically_normal().string());
  path_.push_back(GOUGE_INSTALL_PLUGIN_DIR);
}

std::string PluginManager::locate(const std::string& name) const {
  for (const auto& dir : path_) {
    fs::path p = fs::path(dir) / file_for(name);
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "";
}

std::vector<std::string> PluginManager::discover() const {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& dir : path_)
    for (const auto& f : plugin_files(dir))
      if (seen.insert(f.filename().string()).second) out.push_back(f.string());
  return out;
}

std::vector<std::pair<std::string, std::string>> PluginManager::shadowed() const {
  std::vector<std::pair<std::string, std::string>> out;
  std::map<std::string, std::string> first;
  for (const auto& dir : path_) {
    for (const auto& f : plugin_files(dir)) {
      auto [it, fresh] = first.emplace(f.filename().string(), f.string());
      // The same directory twice on the path is not a second copy.
      std::error_code ec;
      if (!fresh && fs::weakly_canonical(f, ec) != fs::weakly_canonical(it->second, ec))
        out.emplace_back(f.string(), it->second);
    }
  }
  return out;
}

LoadedPlugin PluginManager::inspect(const std::string& path) {
  void* h = nullptr;
  const PluginInfo* info = open_checked(path, &h);
  // A scene loads plugins by file name: a renamed file would never load.
  const std::string stem = fs::path(path).stem().string();
  if (stem.rfind("gouge_", 0) == 0 && stem.substr(6) != info->name)
    throw Error("plugin file '" + path + "' calls itself '" + info->name + "': a scene listing '" + stem.substr(6) +
                "' would refuse it; name the file " + file_for(info->name));
  return describe(info, path);  // handle stays open: the specs point into it
}

const LoadedPlugin& PluginManager::load(const std::string& name_or_path) {
  bool is_path = name_or_path.find('/') != std::string::npos;
  for (const auto& lp : loaded_)
    if ((is_path && lp->path == name_or_path) || (!is_path && lp->name == name_or_path)) return *lp;
  std::string path = is_path ? name_or_path : locate(name_or_path);
  if (path.empty()) {
    std::string dirs;
    for (const auto& d : path_) dirs += "\n  " + d;
    throw Error("plugin '" + name_or_path + "' not found: no " + file_for(name_or_path) + " in the plugin search path:" +
                dirs + "\n(set GOUGE_PLUGIN_PATH to add directories; `gouge plugins` lists what is found)");
  }
  void* h = nullptr;
  const PluginInfo* info = open_checked(path, &h);
  if (!is_path && name_or_path != info->name)
    throw Error("plugin file '" + path + "' calls itself '" + info->name + "', expected '" + name_or_path + "'");
  for (const auto& lp : loaded_)
    if (lp->name == info->name)
      throw Error("two plugins are called '" + lp->name + "': '" + lp->path + "' and '" + path + "'");
  auto lp = std::make_unique<LoadedPlugin>(describe(info, path));
  for (const auto& c : lp->components) {
    if (const ComponentSpec* other = find(c.kind, c.name))
      throw Error(std::string(to_string(c.kind)) + " '" + c.name + "' is provided by both plugin '" + other->plugin +
                  "' and plugin '" + lp->name + "'");
  }
  loaded_.push_back(std::move(lp));
  return *loaded_.back();
}

const ComponentSpec* PluginManager::find(ComponentKind kind, const std::string& name) const {
  for (const auto& lp : loaded_)
    for (const auto& c : lp->components)
      if (c.kind == kind && c.name == name) return &c;
  return nullptr;
}

std::vector<std::string> PluginManager::names(ComponentKind kind) const {
  std::vector<std::string> out;
  for (const auto& lp : loaded_)
    for (const auto& c : lp->components)
      if (c.kind == kind) out.push_back(c.name);
  return out;
}

}  // namespace gouge
