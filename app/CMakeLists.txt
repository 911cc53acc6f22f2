# The testbed executable: the top layer, argument parsing and printing; runner/ (the library
# API) runs the scenarios.
add_library(testbed_app STATIC run_command.cc progress_bar.cc force_study_command.cc
                               backends_command.cc)
target_include_directories(testbed_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_app PUBLIC testbed_runner testbed_study testbed_sweep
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
