# The replay backend: its log reader against damaged files, its devices against small
# recordings (stepped and real-time clocks, the end of a recording), and end to end: the demo
# recorded, then replayed through the backend, gives the recording's metrics.
testbed_add_test(NAME hal_replay_test SOURCES replay_log_test.cc replay_devices_test.cc
                 LIBS testbed_hal_replay testbed_hal_backends)
testbed_add_test(NAME replay_run_test SOURCES replay_run_test.cc LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(replay_run_test PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(replay_run_test testbed)
# The log reader's fuzzer replayed on its seed corpus in the ordinary build.
add_executable(replay_log_fuzz_replay ${PROJECT_SOURCE_DIR}/tests/protocols/fuzz_replay_main.cc
                                      ${PROJECT_SOURCE_DIR}/fuzz/replay_log_fuzzer.cc)
target_include_directories(replay_log_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(replay_log_fuzz_replay PRIVATE testbed_hal_replay fmt::fmt testbed_warnings)
add_test(NAME FuzzRegression.replay_logCorpusKeepsTheFuzzerInvariants
         COMMAND replay_log_fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz replay_log)
