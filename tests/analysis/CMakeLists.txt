# analysis tests: step metrics on responses with closed-form metrics, the summary statistics.
testbed_add_test(NAME analysis_test SOURCES step_metrics_test.cc statistics_test.cc
                 LIBS testbed_analysis)
