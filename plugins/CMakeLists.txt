# Each subdirectory builds one plugin: a MODULE library gouge_<name>.so that a
# scene loads by listing <name> under `plugins:`.
add_subdirectory(integrator)
add_subdirectory(body_force)
add_subdirectory(basic_measurements)
add_subdirectory(csv_writer)
add_subdirectory(collider)
add_subdirectory(cundall_strack)
add_subdirectory(walls)
add_subdirectory(packing)
add_subdirectory(layer_measurements)
add_subdirectory(contact_memory)
add_subdirectory(rate_state)
add_subdirectory(vtk_writer)
