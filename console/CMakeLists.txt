# testbed_console: `testbed console`, the operator's web page (seed 2's test GUI, thesis 4.1).
# HTTP by Debian's cpp-httplib; runs are child processes of the testbed binary, so a run started
# here is exactly a `testbed run` and cannot take the console down.
pkg_check_modules(CPPHTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(testbed_console STATIC event_hub.cc request_guard.cc run_request.cc scenario_catalog.cc
                                   child_run.cc csv_tail.cc run_tail.cc file_serving.cc folder_watch.cc
                                   request_gate.cc gated_http_server.cc console_server.cc)
target_include_directories(testbed_console PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(testbed_console PRIVATE
                           TESTBED_CONSOLE_SOURCE_STATIC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/static")
target_link_libraries(testbed_console PUBLIC testbed_scenario nlohmann_json::nlohmann_json
                                      PRIVATE PkgConfig::CPPHTTPLIB fmt::fmt Threads::Threads
                                              testbed_child_process testbed_warnings)

# The page's files go next to the binary's install: <prefix>/share/testbed/console/.
install(DIRECTORY static/ DESTINATION share/testbed/console)
# Not in a unity batch (TESTBED_UNITY_BUILD): cpp-httplib includes <resolv.h>, whose `_res`
# macro breaks the Eigen headers of any file after it in the batch.
set_source_files_properties(console_server.cc gated_http_server.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
