# The testbed executable: the top layer, wiring scenarios, backends, tasks and the renderer.
add_library(testbed_app STATIC cell.cc prepared_run.cc run_command.cc render_observer.cc
                               progress_bar.cc metrics_json.cc teach_step.cc
                               force_run.cc force_study_command.cc backends_command.cc
                               drawing_outputs.cc fingerprint_run.cc)
target_include_directories(testbed_app PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(testbed_app PRIVATE TESTBED_SOURCE_MODELS_DIR="${TESTBED_MODELS_DIR}")
target_link_libraries(testbed_app PUBLIC testbed_tasks testbed_hal_backends
                                         testbed_render testbed_report testbed_sweep
                                         nlohmann_json::nlohmann_json
                                  PRIVATE fmt::fmt testbed_warnings)
# `testbed sweep` (sweep/ does the work; this is its command-line wiring and validation).
target_sources(testbed_app PRIVATE sweep_command.cc)
# What `testbed virtual ur` and `testbed virtual abb` share: the cell they serve, their --fault
# texts, serving until a signal or their duration.
target_sources(testbed_app PRIVATE virtual_server_wiring.cc)
# Ctrl-C and SIGTERM as a request to stop, for `testbed run` and the virtual peers.
target_sources(testbed_app PRIVATE stop_on_signal.cc)
# `testbed virtual ur` (virtual/ur does the work).
target_sources(testbed_app PRIVATE virtual_command.cc)
target_link_libraries(testbed_app PRIVATE testbed_virtual_ur)
# `testbed virtual sensor` (virtual/sensor does the work).
target_sources(testbed_app PRIVATE virtual_sensor_command.cc)
target_link_libraries(testbed_app PRIVATE testbed_virtual_sensor)
# `testbed console` (console/ does the work).
target_sources(testbed_app PRIVATE console_command.cc)
target_link_libraries(testbed_app PUBLIC testbed_console)
# `testbed virtual abb` (virtual/abb does the work).
target_sources(testbed_app PRIVATE virtual_abb_command.cc)
target_link_libraries(testbed_app PRIVATE testbed_virtual_abb)

add_executable(testbed main.cc)
target_compile_definitions(testbed PRIVATE TESTBED_VERSION="${PROJECT_VERSION}")
target_link_libraries(testbed PRIVATE testbed_app CLI11::CLI11 fmt::fmt testbed_warnings)
# The binary is build/testbed (README): no bin/ subfolder.
set_target_properties(testbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS testbed RUNTIME DESTINATION bin)
