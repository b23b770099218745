# Deliberately broken plugins for the loader's refusal tests.
set(dir "${CMAKE_CURRENT_BINARY_DIR}")
gouge_add_plugin(bad_abi SOURCES bad_abi.cpp OUTPUT_DIRECTORY "${dir}")
gouge_add_plugin(no_entry SOURCES no_entry.cpp OUTPUT_DIRECTORY "${dir}")
gouge_add_plugin(bad_build_id SOURCES bad_build_id.cpp OUTPUT_DIRECTORY "${dir}")
gouge_add_plugin(good_test SOURCES good_test.cpp OUTPUT_DIRECTORY "${dir}")
# The same plugin compiled with libstdc++'s old std::string: it cannot bind to
# the core (its symbols are mangled differently), and the loader must say why.
gouge_add_plugin(old_string_abi SOURCES good_test.cpp OUTPUT_DIRECTORY "${dir}")
target_compile_definitions(gouge_plugin_old_string_abi PRIVATE _GLIBCXX_USE_CXX11_ABI=0)
add_custom_target(gouge_test_plugins DEPENDS gouge_plugin_bad_abi gouge_plugin_no_entry gouge_plugin_bad_build_id
                                             gouge_plugin_good_test gouge_plugin_old_string_abi)
