gouge_add_plugin(cundall_strack SOURCES plugin.cpp cundall_strack.cpp)
target_compile_options(gouge_plugin_cundall_strack PRIVATE ${GOUGE_WARNINGS})
