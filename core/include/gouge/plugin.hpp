// The plugin ABI. A plugin is a shared library exporting one C entry point,
//
//   extern "C" const gouge::PluginInfo* gouge_plugin_info();
//
// returning a versioned description. The loader refuses a library without the
// entry point, with another ABI version, or built by an incompatible compiler.
// See docs/plugin-guide.md; the file to copy is docs/examples/anchor_spring_plugin/anchor_spring.cpp.
#pragma once

#include <cstdint>

#include "gouge/component.hpp"

namespace gouge {

// Bump when anything a plugin sees changes layout or meaning: this struct,
// Scene, Table, Params, the component interfaces.
// 2: ColumnSpec gained `initial`. 3: Generator gained report().
// 4: Scene gained particles_generation and the `uid` column; rows may be
//    re-sorted (Table::permute). 5: Engine gained stored_energy().
// 6: Writer gained files() and check_resume().
// 7: PublishedQuantity gained `compute` (Scene::publish_computed, quantity_value);
//    Access gained Provide.
// 8: ComponentSpec gained `example`.
// 9: Table's columns are gouge::Column (storage on a cache line, not
//    std::vector<T>'s allocator) and gained the Int8 type; Scene gained the
//    workspace, uniform_stiffness and particle_split (the last four changed
//    layout under ABI 8 without a bump).
inline constexpr std::uint32_t kPluginAbiVersion = 9;

// The C++ ABI a plugin was compiled against; must match the host's exactly.
#define GOUGE_STR2(x) #x
#define GOUGE_STR(x) GOUGE_STR2(x)
inline constexpr const char* kPluginBuildId =
    "gxx-abi-" GOUGE_STR(__GXX_ABI_VERSION) "/cxx11-abi-" GOUGE_STR(_GLIBCXX_USE_CXX11_ABI);
#undef GOUGE_STR
#undef GOUGE_STR2

inline constexpr const char* kPluginEntryPoint = "gouge_plugin_info";

struct PluginInfo {
  std::uint32_t abi_version;  // first, so any version can be read
  std::uint32_t info_size;    // sizeof(PluginInfo) as the plugin saw it
  const char* build_id;       // kPluginBuildId as the plugin saw it
  const char* name;           // must match the file: gouge_<name>.so
  const char* version;
  const char* summary;
  void (*register_components)(ComponentRegistry&);
};

// For the entry point: fills the version fields from the headers the plugin
// was compiled with.
constexpr PluginInfo make_plugin_info(const char* name, const char* version, const char* summary,
                                      void (*register_components)(ComponentRegistry&)) {
  return PluginInfo{kPluginAbiVersion, sizeof(PluginInfo), kPluginBuildId, name, version, summary,
                    register_components};
}

}  // namespace gouge

#define GOUGE_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))
