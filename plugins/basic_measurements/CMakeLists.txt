gouge_add_plugin(basic_measurements SOURCES plugin.cpp kinetic_energy.cpp probe.cpp quantity.cpp)
target_compile_options(gouge_plugin_basic_measurements PRIVATE ${GOUGE_WARNINGS})
