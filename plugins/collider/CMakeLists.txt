gouge_add_plugin(collider SOURCES plugin.cpp verlet_collider.cpp pair_search.cpp)
target_compile_options(gouge_plugin_collider PRIVATE ${GOUGE_WARNINGS})
