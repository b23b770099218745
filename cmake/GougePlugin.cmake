# gouge_add_plugin(<name> SOURCES <files...> [LIBRARIES <libs...>])
#
# Builds a gouge plugin: a MODULE library named gouge_<name>.so that the runner
# dlopen()s when a scene lists <name> under `plugins:`. Used in-tree and, after
# `find_package(gouge)`, by out-of-tree plugins (see docs/plugin-guide.md).
function(gouge_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "gouge_add_plugin(${name}): SOURCES is required")
  endif()
  set(target gouge_plugin_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET gouge_core)
    target_link_libraries(${target} PRIVATE gouge_core ${ARG_LIBRARIES})
  else()
    target_link_libraries(${target} PRIVATE gouge::gouge_core ${ARG_LIBRARIES})
  endif()
  # gouge's own compile options (CMakeLists.txt), also out of tree: sqrt()
  # without the errno check in every contact.
  target_compile_options(${target} PRIVATE -fno-math-errno)
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "gouge_${name}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED GOUGE_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${GOUGE_PLUGIN_OUTPUT_DIR}")
  endif()
  # Plugins built into an explicit directory (the tests' broken plugins) are not installed.
  if(DEFINED GOUGE_PLUGIN_SUBDIR AND TARGET gouge_core AND NOT ARG_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${target} LIBRARY DESTINATION "${GOUGE_PLUGIN_SUBDIR}")
  endif()
endfunction()
