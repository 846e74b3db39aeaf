# Tests mirror src/: tests/<area>/<file>_test.cc. Labels: unit (no GL), render (EGL + MuJoCo),
# vergence, hil, viewer (a window under Xvfb), paper (the paper's experiments on small inputs),
# pursuit (moving targets: short trials against issue 27's bars).
# python_nosan: the Python module's pytest suites (tests/python, Release tree only).
# lint_nosan: the sources match .clang-format (SourceFormat, Release tree only). slurm_nosan: a
# sweep through a real Slurm started on this machine (Release tree only).
# Benchmarks live in one Google Benchmark binary, smart_bench (tests/bench).
include(GoogleTest)

# One variable only: gtest_discover_tests splits a list given as ENVIRONMENT into separate
# arguments, so a second variable never reached the tests. The sanitizers' options are compiled
# into every test binary instead (support/sanitizer_options.cc), and UBSan findings abort through
# -fno-sanitize-recover (top-level CMakeLists.txt), in the tests and in the smart they spawn.
set(SMART_TEST_ENV "SMART_HOME=${SMART_SOURCE_DIR}")

# Shared test support: running the smart binary, temp scenes that include the head, one GL context.
add_library(smart_test_support STATIC support/run_smart.cc support/scene_files.cc)
target_include_directories(smart_test_support PUBLIC ${SMART_SOURCE_DIR}/tests)
target_link_libraries(smart_test_support PUBLIC smart_sim)
target_compile_definitions(smart_test_support PRIVATE SMART_BINARY_PATH="$<TARGET_FILE:smart>")

# smart_add_test(NAME LABEL source... LIBS lib...)
function(smart_add_test name label)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} ${SMART_SOURCE_DIR}/tests/support/sanitizer_options.cc)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${SMART_SOURCE_DIR}/tests)
  add_dependencies(${name} smart)
  # ctest runs two tests at a time (scripts/test); the bench paces the firmware at real time and
  # the viewer's tests wait on X events, so those run alone, with no other test sharing the cores.
  set(serial FALSE)
  if(label MATCHES "^(hil|hil_nosan|viewer)$")
    set(serial TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${label} ENVIRONMENT "${SMART_TEST_ENV}"
                                  RUN_SERIAL ${serial})
endfunction()

foreach(area core head sim camera saliency attention stereo calibration controllers config backends eval hw cli viewer fuzz python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The sources keep the project's .clang-format (checked once, in the Release tree: the label
# ends in nosan, which the sanitizer run leaves out).
find_program(SMART_CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
add_test(NAME SourceFormat
         COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${SMART_CLANG_FORMAT}
                 -DSOURCE_DIR=${SMART_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(SourceFormat PROPERTIES LABELS lint_nosan)

# The folders include each other without cycles, and the seam, attention, the controller and the
# serial backend include no simulator header.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME IncludeGraph
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_include_graph.py
                 ${SMART_SOURCE_DIR})
set_tests_properties(IncludeGraph PROPERTIES LABELS unit)

# A real Slurm (munged, slurmctld, slurmd started by the test, stopped by their pids): a sharded
# sweep through scripts/slurm with a failed shard resubmitted, merged equal to one process. Once,
# in the Release tree (label ending in nosan); the issue's bar is 5 minutes.
add_test(NAME SlurmSweep.ArrayOfSixShardsWithAFailureResubmittedMergesEqual
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_sweep_test.sh $<TARGET_FILE:smart>
                 ${SMART_SOURCE_DIR})
set_tests_properties(SlurmSweep.ArrayOfSixShardsWithAFailureResubmittedMergesEqual
                     PROPERTIES LABELS slurm_nosan TIMEOUT 300 ENVIRONMENT "${SMART_TEST_ENV}")

if(SMART_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
