# libFuzzer targets (issue P8; scripts/fuzz.sh builds and runs them). Need
# clang and a build whose code is coverage-instrumented:
#   CC=clang CXX=clang++ cmake -DGOUGE_SANITIZE=address,undefined,fuzzer-no-link -DGOUGE_BUILD_FUZZERS=ON
find_package(HDF5 REQUIRED COMPONENTS C)
foreach(target fuzz_scene fuzz_set fuzz_packing fuzz_checkpoint)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE gouge_core ${HDF5_C_LIBRARIES})
  target_include_directories(${target} PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(${target} gouge_plugin_integrator gouge_plugin_collider gouge_plugin_cundall_strack
                   gouge_plugin_contact_memory gouge_plugin_packing)
endforeach()
