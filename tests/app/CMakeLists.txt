# End-to-end: the testbed binary on the shipped scenarios, as a user runs it.
testbed_add_test(NAME app_test SOURCES run_test.cc bad_input_test.cc render_test.cc lines_test.cc
                 force_run_test.cc force_study_test.cc hil_test.cc
                 LIBS nlohmann_json::nlohmann_json ${OpenCV_LIBS} testbed_sim)
target_compile_definitions(app_test PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(app_test testbed)
