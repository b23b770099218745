# GoogleTest suite, run by ctest. Each test_*.cpp is one executable.
find_package(GTest REQUIRED)
include(GoogleTest)

# Test-only plugins (a wrong ABI, a library without the entry point, ...),
# kept out of the real plugin directory so `gouge plugins` never sees them.
add_subdirectory(plugins)

function(gouge_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE gouge_core GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${name} PRIVATE
    GOUGE_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GOUGE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    GOUGE_TEST_BINARY="$<TARGET_FILE:gouge>"
    GOUGE_TEST_PLUGIN_DIR="${GOUGE_PLUGIN_OUTPUT_DIR}"
    GOUGE_TEST_BAD_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/plugins")
  target_compile_options(${name} PRIVATE ${GOUGE_WARNINGS})
  gtest_discover_tests(${name} WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" DISCOVERY_TIMEOUT 30)
endfunction()

# Core: parsing and validation
gouge_test(test_units)
gouge_test(test_table)
gouge_test(test_balance)
gouge_test(test_thread_team)
gouge_test(test_config)
gouge_test(test_params)
# Core: engines, plugins, output
gouge_test(test_engine_order)
gouge_test(test_plugins)
gouge_test(test_output)
gouge_test(test_runner)
gouge_test(test_stability)
gouge_test(test_branch)
gouge_test(test_extreme)
gouge_test(test_damping_frame)
add_dependencies(test_plugins gouge_test_plugins)
add_dependencies(test_runner gouge gouge_test_plugins)

# The example out-of-tree plugin, built against an installed gouge.
add_test(NAME out_of_tree_plugin
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.sh" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}")
# Every in-tree scene's engines write only what their contracts declare (P10).
add_test(NAME contract_check_scenes
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/contract_check_scenes.sh" "${CMAKE_SOURCE_DIR}" "$<TARGET_FILE:gouge>")
# ParaView output (P9): the vtk_snapshots writer and `gouge export-vtk` give
# the same files, which VTK reads back as the HDF5 snapshots say.
add_test(NAME vtk_output
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/vtk_output_test.sh" "${CMAKE_SOURCE_DIR}" "$<TARGET_FILE:gouge>")
# The Python package (P9) on a real run, and `gouge plot` through the runner.
add_test(NAME python_package
         COMMAND /usr/bin/python3 -m unittest discover -s "${CMAKE_SOURCE_DIR}/python/tests" -v)
set_tests_properties(python_package PROPERTIES
                     ENVIRONMENT "GOUGE_BIN=$<TARGET_FILE:gouge>;PYTHONPATH=${CMAKE_SOURCE_DIR}/python")
# The HTML reference builds without a warning (a broken link or heading fails it).
add_test(NAME docs_html COMMAND bash "${CMAKE_SOURCE_DIR}/scripts/build_docs.sh" "${CMAKE_BINARY_DIR}/html")
# Every relative link of the Markdown docs names a file and heading that exist.
add_test(NAME docs_links COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/scripts/check_links.py")
# The Debian package (P9): built by cpack, unpacked, run from its files alone.
add_test(NAME deb_package
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/deb_package.sh" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}")
# docs/plugins.md's generated parts (parameter tables, contracts, which scene
# uses what) match the code (scripts/gen_docs.py --check).
add_test(NAME docs_generated
         COMMAND /usr/bin/python3 "${CMAKE_SOURCE_DIR}/scripts/gen_docs.py" --check --gouge "$<TARGET_FILE:gouge>")
# The out-of-tree contact law (P10): built against the installed headers, run
# on the sheared layer beside the built-in law (energy, mu_f, speed).
add_test(NAME hertz_mindlin_example
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/hertz_mindlin_example.sh" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}")
set_tests_properties(hertz_mindlin_example PROPERTIES RUN_SERIAL TRUE)

# Physics (P2)
gouge_test(test_contact_physics)
# The batched law's two-lane arithmetic against plain doubles, bit for bit.
gouge_test(test_lanes)
# The batched Cundall-Strack law against its one-contact reference form, bit for bit, on sheared layers.
gouge_test(test_law_reference)
target_include_directories(test_law_reference PRIVATE "${CMAKE_SOURCE_DIR}/plugins/cundall_strack")
# The force reduction's two forms against a plain sum in its documented order, bit for bit.
gouge_test(test_reduction)
# The collider's pair search is compiled in directly, to compare it with brute force.
gouge_test(test_collider "${CMAKE_SOURCE_DIR}/plugins/collider/pair_search.cpp")
target_include_directories(test_collider PRIVATE "${CMAKE_SOURCE_DIR}/plugins/collider")
gouge_test(test_determinism)
# The wall servo with a viscous dashpot at its default gain (the sheared 2000-disk layer, 2500 steps).
gouge_test(test_servo)
# The deferred force reset: a law that puts its sums, the core's zeroing before any other engine and at a step's end.
gouge_test(test_force_reset)

# Whole-output self-tests of a sheared layer (issue P2 bands for µp = 0.3).
add_test(NAME shear_layer_no_rolling
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/shear_layer_selftest.sh" "${CMAKE_SOURCE_DIR}" "$<TARGET_FILE:gouge>" 0 0.5 0.7)
add_test(NAME shear_layer_free_rolling
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/shear_layer_selftest.sh" "${CMAKE_SOURCE_DIR}" "$<TARGET_FILE:gouge>" 1 0.2 0.35)
gouge_test(test_contact_memory)
gouge_test(test_rate_state)

# The benchmark's fairness check passes equal work and refuses unequal work (issue P11).
add_test(NAME bench_fairness
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/bench_fairness.sh" "${CMAKE_SOURCE_DIR}")
# The benchmark's layer cut keeps its walls closed at the seam (issue P11).
add_test(NAME bench_make_layer_walls
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/make_layer_walls.py" "${CMAKE_SOURCE_DIR}")
# The benchmark harness end to end at 1e3 disks, gouge, YADE and LAMMPS (issue P6).
add_test(NAME bench_smoke
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/bench_smoke.sh" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}")

# CI subset of the YADE cross-check (issue P5).
add_test(NAME yade_parity
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/yade_parity_selftest.sh" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}")

# `gouge sweep` end to end: runs, index, resume after SIGTERM (bit for bit),
# mpirun ranks (skipped without mpirun), the Slurm script, bad input.
foreach(part basic resume mpi slurm errors)
  add_test(NAME sweep_${part}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.sh" ${part} "${CMAKE_SOURCE_DIR}" "$<TARGET_FILE:gouge>")
  # sweep_resume runs real cases under kill and resume: ~17 s in Release,
  # 157 s under ASan on the loaded 2-core machine; the timeout only guards a hang.
  set_tests_properties(sweep_${part} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 420)
endforeach()

# The hostile-input corpus (issue P8): each case's exit code and message, and
# no earlier output or input changed (tests/hostile/cases.py).
set(_corpus_flags "")
if(GOUGE_SANITIZE MATCHES "address")
  set(_corpus_flags --sanitized)
endif()
add_test(NAME hostile_corpus
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/hostile/run_corpus.py" "$<TARGET_FILE:gouge>" ${_corpus_flags})
set_tests_properties(hostile_corpus PROPERTIES TIMEOUT 300)

# Restart exactness and determinism over 1-4 threads, on the real runner,
# for every state a run carries (tests/restart/restart_matrix.py).
add_test(NAME restart_matrix
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/restart/restart_matrix.py" "$<TARGET_FILE:gouge>")
set_tests_properties(restart_matrix PROPERTIES TIMEOUT 900)

# A full disk (a file-size limit, and a small tmpfs where mount is allowed)
# ends a run with the path and the reason, keeps what was flushed and the
# last good checkpoint, which resumes to the same bits (tests/faults/disk_full.py).
add_test(NAME disk_full
         COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/faults/disk_full.py" "$<TARGET_FILE:gouge>")
# 263 s instrumented (scripts/sanitize.sh) on the AMD EPYC machine, and over
# 300 s when ctest ran it beside the longest tests: the timeout only guards a
# hang, so an instrumented build gets three times as long.
if(GOUGE_SANITIZE)
  set_tests_properties(disk_full PROPERTIES TIMEOUT 900)
else()
  set_tests_properties(disk_full PROPERTIES TIMEOUT 300)
endif()

# validation/lib/study.py (the error-against-run-time study tool) on a tiny scene.
add_test(NAME study_selftest
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/study_selftest.sh" "${CMAKE_SOURCE_DIR}" "$<TARGET_FILE:gouge>")

# The quick set of the Morgan (2002) reproduction: consolidation, a small
# Figure 1 sweep, the analysis into summary.json and its checks (~1 min).
add_test(NAME morgan2002_quick
         COMMAND bash -c "rm -rf \"$1\" && GOUGE=\"$2\" QUICK_OUT=\"$1\" bash \"$3\" --quick" _
                 "${CMAKE_CURRENT_BINARY_DIR}/morgan2002_quick" "$<TARGET_FILE:gouge>"
                 "${CMAKE_SOURCE_DIR}/validation/morgan2002/run.sh")
set_tests_properties(morgan2002_quick PROPERTIES TIMEOUT 900)
