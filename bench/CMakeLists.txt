# Benchmarks (Google Benchmark). Each prints its figures as ratios against a baseline measured in
# the same run. `make bench` runs them all. They are not in the default build (`make test` from
# cold is mostly compile time): the `benchmarks` target builds them, for `make bench` and for
# `make check`, which keeps them compiling in CI.
add_custom_target(benchmarks)
function(testbed_add_bench name)
  add_executable(${name} EXCLUDE_FROM_ALL ${ARGN})
  add_dependencies(benchmarks ${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE TESTBED_MODELS_DIR="${TESTBED_MODELS_DIR}")
  target_link_libraries(${name} PRIVATE benchmark::benchmark nlohmann_json::nlohmann_json testbed_warnings)
endfunction()

testbed_add_bench(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE testbed_hal_sim testbed_outputs testbed_kinematics testbed_tasks)

testbed_add_bench(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE testbed_render testbed_media_io)

testbed_add_bench(sysid_bench sysid_bench.cc)
target_link_libraries(sysid_bench PRIVATE testbed_sysid)

# Orocos KDL: the peer the kinematics benchmark compares against (no imported target).
find_package(orocos_kdl REQUIRED)
testbed_add_bench(kinematics_bench kinematics_bench.cc kinematics_bench_irb120.cc)
target_include_directories(kinematics_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(kinematics_bench PRIVATE testbed_kinematics ${orocos_kdl_LIBRARIES})

testbed_add_bench(force_control_bench force_control_bench.cc)
target_link_libraries(force_control_bench PRIVATE testbed_force_control)

# The real-time loop's timing (a timed run: period deviation percentiles, missed cycles).
testbed_add_bench(realtime_loop_bench realtime_loop_bench.cc)
target_link_libraries(realtime_loop_bench PRIVATE testbed_tasks testbed_hal_mock testbed_analysis)

# The image planner (issue "Draw any black-and-white image"): time and pen-up travel vs greedy.
testbed_add_bench(drawing_bench drawing_bench.cc)
target_link_libraries(drawing_bench PRIVATE testbed_drawing)

# The serial force sensors through a pty (a timed run: latency and frame-interval percentiles).
add_executable(serial_bench EXCLUDE_FROM_ALL serial_bench.cc)
add_dependencies(benchmarks serial_bench)
target_include_directories(serial_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(serial_bench PRIVATE testbed_virtual_sensor testbed_net testbed_analysis
                                           testbed_protocol_arduino testbed_protocol_optoforce
                                           testbed_warnings)
