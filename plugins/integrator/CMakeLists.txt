gouge_add_plugin(integrator SOURCES plugin.cpp force_resetter.cpp newton.cpp)
target_compile_options(gouge_plugin_integrator PRIVATE ${GOUGE_WARNINGS})
