# testbed_analysis: metrics of recorded responses (step metrics, stepinfo style) and the summary
# statistics (mean, percentile) every layer takes of a sample. No robot code.
add_library(testbed_analysis STATIC step_metrics.cc statistics.cc)
target_include_directories(testbed_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_analysis PRIVATE testbed_warnings)
