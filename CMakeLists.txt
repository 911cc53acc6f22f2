cmake_minimum_required(VERSION 3.25)
project(testbed VERSION 0.1.0 LANGUAGES C CXX)

# The build graph is the architecture: each folder is one target and links only downward
# (A <- B: B links A).
#   kinematics    <- controllers (+ controllers/force: testbed_force_control)
#   analysis, sensing, sysid (pure computation: statistics and metrics, sensor models,
#                 identification)
#   sim           <- render, hal_sim                (MuJoCo; nothing else links it)
#   media_io      (image and video files, thinning: OpenCV's codecs in a plugin loaded on use)
#   net           (TCP, UDP, serial ports, ptys with bounded waits; no protocol, no robot code)
#   protocols/*   (one codec a protocol, pure bytes <-> structs; no sockets)
#   child_process (a child that dies with its parent; POSIX only)
#   hal           <- hal_mock, hal_sim, hal_replay, hal_command (+ child_process);
#                    net, protocols <- hal_ur, hal_abb, hal_serial
#   hal_*, scenario <- hal_backends (backends by name: the registry, one row per backend)
#   scenario      (YAML schema and loader; links none of ours). The settings structs of the
#                 sections live header-only beside their code (hal/<backend>/*_config.h,
#                 tasks/*_config.h, controllers/*_config.h, sim/world_config.h,
#                 render/render_config.h), include only scenario/checks.h, and are included by
#                 scenario.h, not linked: a layer that includes the scenario sees them
#   outputs       (CSV logs, paper image; no robot code) <- media_io
#   tool          <- scenario, outputs (the tool model and the ink recorder)
#   virtual/*     <- net, protocols, hal_sim, tool, outputs (the cell served as a UR, an IRC5, a
#                    serial sensor; never links tasks/ or a backend other than sim)
#   drawing       <- media_io, analysis (image -> pen strokes)
#   report        <- sysid, media_io, outputs (plots, report.html; reads run folders)
#   tasks         <- tool, controllers, hal, scenario, outputs, analysis, sensing, sysid, drawing
#                    (joins controllers to the HAL; the task registry: task.type -> check, plan,
#                    run, metrics, outputs)
#   runner        <- tasks, hal_backends, sim, render, report (the library API: run_scenario)
#   study         <- runner, report, sensing, sysid (seed 2's force study: runs in process)
#   sweep         <- scenario, report, analysis, child_process (many runs of one scenario, as
#                    child processes)
#   console       <- scenario, child_process (the operator's web page; runs are child processes)
#   app           <- runner, study, virtual/*, sweep, console (the testbed executable: arguments,
#                    printing)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(TESTBED_BUILD_TESTS "Build the unit tests" ON)
option(TESTBED_BUILD_BENCH "Build the benchmarks" ON)
option(TESTBED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TESTBED_FUZZ "Build the libFuzzer targets (clang only)" OFF)

find_package(mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio ximgproc)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Warnings apply to our targets only (not to third-party headers).
add_library(testbed_warnings INTERFACE)
target_compile_options(testbed_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(TESTBED_SANITIZE)
  target_compile_options(testbed_warnings INTERFACE -fsanitize=address,undefined
                                                    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(testbed_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Where models live in the source tree; the app also looks next to the scenario file.
set(TESTBED_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/models")

# Unity builds of the libraries, the app and the tests: each target compiles as batches of up to 8 of its
# files, so the Eigen, fmt, JSON and YAML headers are parsed once a batch instead of once a file
# (testbed_app: 105 -> 46 CPU-seconds; the libraries were 60 % of a cold build). A file
# whose file-local names clash with a neighbour's is kept out of the batches in its folder's
# CMakeLists.txt (tests/ batches its test files the same way). The fuzz build compiles file by
# file; `make check-standalone` checks that every file compiles on its own (and is `make tidy`'s
# tree); the ASan build of `make check` asks for batches itself.
if(TESTBED_SANITIZE OR TESTBED_FUZZ)
  set(testbed_unity_default OFF)  # also for a tree configured before this option existed
else()
  set(testbed_unity_default ON)
endif()
option(TESTBED_UNITY_BUILD "Compile the libraries, the app and the tests in unity batches"
       ${testbed_unity_default})
set(CMAKE_UNITY_BUILD ${TESTBED_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
add_subdirectory(kinematics)
add_subdirectory(controllers)
add_subdirectory(analysis)
add_subdirectory(sensing)
add_subdirectory(sysid)
add_subdirectory(sim)
add_subdirectory(media_io)
add_subdirectory(render)
add_subdirectory(net)
add_subdirectory(protocols)
add_subdirectory(hal)
add_subdirectory(virtual)
add_subdirectory(scenario)
add_subdirectory(outputs)
add_subdirectory(tool)
add_subdirectory(drawing)
add_subdirectory(report)
add_subdirectory(tasks)
add_subdirectory(runner)
add_subdirectory(study)
add_subdirectory(child_process)
add_subdirectory(sweep)
add_subdirectory(console)
add_subdirectory(app)
set(CMAKE_UNITY_BUILD OFF)

# Tests and benchmarks are built when their packages are there: `make demo` installs only what
# the testbed binary needs, `make test` adds tools/debian-packages-test.txt and configures again.
if(TESTBED_BUILD_TESTS)
  find_package(GTest QUIET)
  if(GTest_FOUND)
    enable_testing()
    include(GoogleTest)
    add_subdirectory(tests)
  else()
    message(STATUS "GoogleTest not installed: no tests (make test installs it)")
  endif()
endif()
if(TESTBED_FUZZ)
  add_subdirectory(fuzz)
endif()
if(TESTBED_BUILD_BENCH)
  find_package(benchmark QUIET)
  find_package(orocos_kdl QUIET)
  if(benchmark_FOUND AND orocos_kdl_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark or Orocos KDL not installed: no benchmarks (make test "
                   "installs them)")
  endif()
endif()
