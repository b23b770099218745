gouge_add_plugin(vtk_writer SOURCES vtk_snapshots.cpp)
target_compile_options(gouge_plugin_vtk_writer PRIVATE ${GOUGE_WARNINGS})
