gouge_add_plugin(contact_memory SOURCES plugin.cpp healing.cpp static_dynamic.cpp)
target_compile_options(gouge_plugin_contact_memory PRIVATE ${GOUGE_WARNINGS})
