testbed_add_test(NAME scenario_test SOURCES scenario_test.cc fuzz_regression_test.cc
                 LIBS testbed_scenario)
