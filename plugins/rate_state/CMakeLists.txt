gouge_add_plugin(rate_state SOURCES plugin.cpp rate_state.cpp)
target_compile_options(gouge_plugin_rate_state PRIVATE ${GOUGE_WARNINGS})
