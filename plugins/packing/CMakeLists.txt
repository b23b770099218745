gouge_add_plugin(packing SOURCES plugin.cpp particle_material.cpp random_disks.cpp text_file.cpp hdf5_snapshot.cpp packing_text.cpp)
target_compile_options(gouge_plugin_packing PRIVATE ${GOUGE_WARNINGS})
