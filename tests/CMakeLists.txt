# Tests mirror the source tree: tests/<folder>/ tests the target in <folder>/.
# testbed_add_test(NAME name SOURCES a.cc b.cc LIBS target...) builds one gtest binary and
# registers its cases with ctest. TESTBED_MODELS_DIR and TESTBED_SOURCE_DIR are defined in each.
# The test files compile at -Og (TESTBED_TEST_OPTIMIZATION) while the libraries keep the build
# type's -O2: a test file is mostly assertions and set-up, the work is in the libraries, and -Og
# compiles the gtest- and Eigen-heavy files 25-40 % faster. Header code a test instantiates
# (Eigen, inline helpers) is compiled at -Og in that test: slower, the same results (no fast-math,
# no FMA). Empty keeps the build type's flags.
set(TESTBED_TEST_OPTIMIZATION "-Og" CACHE STRING "Optimization flag for the test files only")
if(TESTBED_TEST_OPTIMIZATION AND CMAKE_BUILD_TYPE MATCHES "^(RelWithDebInfo|Release)$")
  add_compile_options(${TESTBED_TEST_OPTIMIZATION})
endif()

# Test binaries in unity batches too (TESTBED_UNITY_BUILD), but for the files whose file-local
# helpers share a neighbour's name (listed in their folder's CMakeLists.txt).
set(CMAKE_UNITY_BUILD ${TESTBED_UNITY_BUILD})

# LABELS: ctest labels for every case of the binary. `realtime`: end-to-end tests that run
# processes paced by the wall clock (a backend against a virtual peer, a console, a sweep):
# `make test` runs them; the sanitizer run leaves them out (`make test-asan`: -LE realtime),
# since they wait on real time and their protocol and parser parts have unit tests of their
# own that it does run.
function(testbed_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest GTest::gtest_main
                                            testbed_warnings)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${T_NAME} PRIVATE TESTBED_MODELS_DIR="${TESTBED_MODELS_DIR}"
                                               TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(T_LABELS)
    gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${T_LABELS}")
  else()
    gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

# TESTBED_SKIP_TEST_DIRS: test folders to leave out (e.g. one mid-edit), "a;b".
set(TESTBED_SKIP_TEST_DIRS "" CACHE STRING "Test folders to leave out of the build")
file(GLOB testbed_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${testbed_test_dirs})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT name IN_LIST TESTBED_SKIP_TEST_DIRS)
    add_subdirectory(${dir})
  endif()
endforeach()

# `make demo` builds only what the demo runs: the testbed target's build graph has no test or
# benchmark in it.
if(CMAKE_GENERATOR STREQUAL "Ninja")
  add_test(NAME DemoTarget.DependsOnNoTestOrBenchmark
           COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-demo-deps.sh ${CMAKE_BINARY_DIR})
endif()

# A fresh build tree has no test costs, so ctest -j would start the long end-to-end tests in
# declaration order, some of them last. Seed it with measured costs (tools/ctest_cost_seed.sh);
# ctest replaces them with its own after the first run.
set(testbed_cost_file ${CMAKE_BINARY_DIR}/Testing/Temporary/CTestCostData.txt)
if(NOT EXISTS ${testbed_cost_file})
  configure_file(${PROJECT_SOURCE_DIR}/tools/ctest_costs.txt ${testbed_cost_file} COPYONLY)
endif()
