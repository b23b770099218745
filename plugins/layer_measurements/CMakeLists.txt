gouge_add_plugin(layer_measurements SOURCES plugin.cpp layer.cpp shear_layer.cpp contact_stats.cpp spin_energy.cpp
                 velocity_profile.cpp energy_balance.cpp contact_average.cpp)
target_compile_options(gouge_plugin_layer_measurements PRIVATE ${GOUGE_WARNINGS})
