# sysid tests: estimators checked against data simulated from known truths (the thesis's force
# loop model, eq. 4.1), with fixed seeds so every number is reproducible.
testbed_add_test(NAME sysid_test
                 SOURCES polynomial_model_test.cc arx_test.cc armax_test.cc validation_test.cc
                         order_search_test.cc experiment_test.cc
                 LIBS testbed_sysid)
testbed_add_test(NAME closed_loop_identification_test
                 SOURCES closed_loop_identification_test.cc
                 LIBS testbed_sysid)
# Not in a unity batch (TESTBED_UNITY_BUILD): file-local helpers named as a neighbour's.
set_source_files_properties(armax_test.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
