gouge_add_plugin(walls SOURCES plugin.cpp wall_row.cpp wall_controller.cpp velocity_program.cpp)
target_compile_options(gouge_plugin_walls PRIVATE ${GOUGE_WARNINGS})
