gouge_add_plugin(rate_state SOURCES plugin.cpp rate_state.cpp)
target_include_directories(gouge_plugin_rate_state PRIVATE "${CMAKE_SOURCE_DIR}/plugins/cundall_strack")
target_compile_options(gouge_plugin_rate_state PRIVATE ${GOUGE_WARNINGS})
