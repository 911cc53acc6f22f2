# testbed_study: seed 2's force study (identification, four controllers, Table 3.1, report) as
# runs of the library API, in this process.
add_library(testbed_study STATIC force_study.cc)
target_include_directories(testbed_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_study PUBLIC testbed_runner
                                    PRIVATE testbed_report testbed_sysid testbed_sensing fmt::fmt
                                            testbed_warnings)
