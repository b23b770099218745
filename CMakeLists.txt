# gouge: a 2D discrete element framework for sheared granular fault gouge.
cmake_minimum_required(VERSION 3.22)
project(gouge VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GOUGE_BUILD_TESTS "Build the GoogleTest suite" ON)

include(GNUInstallDirs)
# Build tree mirrors the install tree, so the runner finds its plugins the same
# way in both: <prefix>/bin/gouge and <prefix>/lib/gouge/plugins/*.so
set(GOUGE_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/gouge/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(GOUGE_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/${GOUGE_PLUGIN_SUBDIR}")
# The runner and plugins find libgouge_core relative to themselves.
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# Only gouge_microbench uses OpenMP (its regions measured beside gouge's
# thread team, core/include/gouge/thread_team.hpp).
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Boost 1.74 REQUIRED)

find_package(Git QUIET)

set(GOUGE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 warns falsely on "literal" + std::string (GCC bug 105651).
  list(APPEND GOUGE_WARNINGS -Wno-restrict)
endif()

# sqrt() without the errno check (a branch and a call in every contact): the
# results are the same IEEE values, only errno is no longer set.
add_compile_options(-fno-math-errno)
# Never fuse a multiply and an add into one rounding: every SIMD width of
# gouge/lanes.hpp, and the scalar code, then give the same bits.
add_compile_options(-ffp-contract=off)

# The SIMD width of the kernels (core/include/gouge/lanes.hpp): sse2 (two
# lanes, any x86-64), avx2 (four; -march=x86-64-v3), avx512 (eight;
# -march=x86-64-v4), or auto: the widest the build machine runs, as GROMACS's
# GMX_SIMD=AUTO does. Results have the same bits in every width. A binary
# built for avx2 or avx512 refuses to start on a CPU without it; build a
# package meant for other machines with -DGOUGE_SIMD=sse2.
set(GOUGE_SIMD "auto" CACHE STRING "SIMD width of the kernels: auto, sse2, avx2, avx512")
set_property(CACHE GOUGE_SIMD PROPERTY STRINGS auto sse2 avx2 avx512)
include(cmake/GougeSimd.cmake)

# Sanitizers (issue P8; scripts/sanitize.sh): e.g. -DGOUGE_SANITIZE=address,undefined.
# Every error halts (no recovery), so a test that trips one fails.
set(GOUGE_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
if(GOUGE_SANITIZE)
  add_compile_options(-fsanitize=${GOUGE_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${GOUGE_SANITIZE})
endif()

include(cmake/GougePlugin.cmake)

add_subdirectory(core)
add_subdirectory(plugins)

if(GOUGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
option(GOUGE_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang; scripts/fuzz.sh)" OFF)
if(GOUGE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
option(GOUGE_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks (validation/bench/micro)" ON)
if(GOUGE_BUILD_BENCHMARKS)
  add_subdirectory(validation/bench/micro)
endif()

# ---- install and CMake package config (find_package(gouge)) ----
include(CMakePackageConfigHelpers)
install(EXPORT gougeTargets NAMESPACE gouge:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/gouge")
# The config is written for the install tree only, into a staging directory:
# a build tree is not a package (find_package(gouge) pointed at it finds no
# config, rather than one without its targets). Install first, then build
# plugins against the prefix (tests/out_of_tree_plugin.sh).
set(GOUGE_PACKAGE_STAGING "${CMAKE_BINARY_DIR}/package-config")
file(REMOVE "${CMAKE_BINARY_DIR}/gougeConfig.cmake" "${CMAKE_BINARY_DIR}/gougeConfigVersion.cmake")  # older build trees
configure_package_config_file(cmake/gougeConfig.cmake.in
  "${GOUGE_PACKAGE_STAGING}/gougeConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/gouge")
write_basic_package_version_file("${GOUGE_PACKAGE_STAGING}/gougeConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${GOUGE_PACKAGE_STAGING}/gougeConfig.cmake" "${GOUGE_PACKAGE_STAGING}/gougeConfigVersion.cmake"
              cmake/GougePlugin.cmake
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/gouge")

# ---- a Debian package (cpack -G DEB in the build tree; tests/deb_package.sh) ----
# The runner, the core library, the plugins, the headers, the CMake package,
# the Python package (share/gouge/python), the scenes (share/gouge/scenes)
# and the docs (share/doc/gouge), under /usr.
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/gouge/scenes)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gouge)
set(CPACK_PACKAGE_VENDOR "gouge")
set(CPACK_PACKAGE_CONTACT "gouge developers <gouge@invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "2D discrete element framework for sheared granular fault gouge")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# The shared libraries' packages from dpkg-shlibdeps; the Python side by name.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-h5py, python3-numpy, python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "paraview, yade, libeigen3-dev, libhdf5-dev, cmake")
include(CPack)
