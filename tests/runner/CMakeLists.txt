# The library API (runner/run_scenario.h) called as the Python bindings will: no command line.
testbed_add_test(NAME runner_test SOURCES run_scenario_test.cc task_registry_test.cc
                 LIBS testbed_runner nlohmann_json::nlohmann_json)
