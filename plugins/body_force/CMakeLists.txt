gouge_add_plugin(body_force SOURCES body_force.cpp)
target_compile_options(gouge_plugin_body_force PRIVATE ${GOUGE_WARNINGS})
