# gouge_core: the scene, engine list, plugin loader, parameters, units, HDF5
# output and checkpoints. Physics lives in plugins/, never here.
configure_file(include/gouge/version.hpp.in "${CMAKE_CURRENT_BINARY_DIR}/include/gouge/version.hpp" @ONLY)

add_custom_target(gouge_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC_DIR=${CMAKE_SOURCE_DIR} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -DDST=${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp -P ${CMAKE_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp
  COMMENT "Recording the git commit")

add_library(gouge_core SHARED
  ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp
  src/error.cpp
  src/units.cpp
  src/config.cpp
  src/params.cpp
  src/table.cpp
  src/scene.cpp
  src/component.cpp
  src/engine_order.cpp
  src/contract_check.cpp
  src/plugin_loader.cpp
  src/simulation.cpp
  src/stability_guard.cpp
  src/h5.cpp
  src/output.cpp
  src/checkpoint.cpp
  src/run_loop.cpp
  src/memory.cpp
  src/reduce.cpp
  src/thread_team.cpp
  src/vtk.cpp
)
add_dependencies(gouge_core gouge_git_commit)
target_include_directories(gouge_core PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_include_directories(gouge_core SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(gouge_core
  PUBLIC Eigen3::Eigen Threads::Threads ${HDF5_C_LIBRARIES}
  PRIVATE yaml-cpp ${CMAKE_DL_LIBS})
target_compile_options(gouge_core PRIVATE ${GOUGE_WARNINGS})
# A plugin built against gouge (in the tree or with find_package(gouge))
# compiles the installed headers' kernels (gouge/lanes.hpp) for the same
# instruction set, and with the same rounding, as gouge itself.
target_compile_options(gouge_core INTERFACE ${GOUGE_SIMD_FLAGS} -ffp-contract=off)
set_target_properties(gouge_core PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                                            EXPORT_NAME gouge_core)

add_executable(gouge runner/main.cpp runner/progress.cpp runner/commands.cpp runner/describe_json.cpp runner/check_json.cpp
                     runner/export_vtk.cpp runner/plot.cpp runner/huge_pages.cpp)
target_link_libraries(gouge PRIVATE gouge_core)
target_sources(gouge PRIVATE runner/sweep.cpp)
target_compile_options(gouge PRIVATE ${GOUGE_WARNINGS})
target_compile_definitions(gouge PRIVATE GOUGE_SOURCE_PYTHON_DIR="${CMAKE_SOURCE_DIR}/python")

install(TARGETS gouge_core EXPORT gougeTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS gouge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The Python package (python/gouge): for `gouge plot` beside the runner, and
# where Debian's python3 imports from (under /usr: /usr/lib/python3/dist-packages).
install(DIRECTORY "${CMAKE_SOURCE_DIR}/python/gouge" DESTINATION ${CMAKE_INSTALL_DATADIR}/gouge/python
        PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY "${CMAKE_SOURCE_DIR}/python/gouge" DESTINATION lib/python3/dist-packages
        PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY include/gouge DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/include/gouge/version.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gouge)
