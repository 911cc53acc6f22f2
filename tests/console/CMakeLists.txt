# The console's server over loopback (in-process server; runs are the testbed binary's children).
pkg_check_modules(CONSOLE_TEST_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
testbed_add_test(NAME console_test SOURCES console_server_test.cc console_parts_test.cc console_drip_test.cc
                 console_signal_test.cc console_command_test.cc
                 LIBS testbed_console PkgConfig::CONSOLE_TEST_HTTPLIB nlohmann_json::nlohmann_json)
target_compile_definitions(console_test PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(console_test testbed)

# The page in headless Chromium (skipped, exit 77, where Chromium cannot start).
add_test(NAME ConsoleInBrowser.FingerprintProgramAndDrawingFromThePage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/console_in_browser.sh $<TARGET_FILE:testbed>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/console_in_browser)
set_tests_properties(ConsoleInBrowser.FingerprintProgramAndDrawingFromThePage PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS realtime)

# `testbed console` as a process of its own: its run ends with it (SIGKILL, SIGHUP).
testbed_add_test(NAME console_children_test SOURCES console_children_test.cc
                 LIBS PkgConfig::CONSOLE_TEST_HTTPLIB nlohmann_json::nlohmann_json
                 LABELS realtime)
target_compile_definitions(console_children_test PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(console_children_test testbed)
