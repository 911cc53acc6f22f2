# The virtual IRC5: the MuJoCo IRB120 cell behind Robot Web Services 1.0 (cpp-httplib's server,
# digest auth from protocols/rws) and EGM (UDP, protocols/egm). Uses sim/ the way the
# sim backend does (through hal/sim). The RWS logic is its own target (no sockets: tests, fuzzer).
add_library(testbed_virtual_abb_rws STATIC rws_logic.cc)
target_include_directories(testbed_virtual_abb_rws PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_virtual_abb_rws PUBLIC testbed_protocol_rws
                                              PRIVATE fmt::fmt testbed_warnings)

find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(testbed_virtual_abb STATIC fault_plan.cc virtual_abb_controller.cc)
target_include_directories(testbed_virtual_abb PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_virtual_abb PUBLIC testbed_virtual_abb_rws testbed_net
                                                 testbed_protocol_egm testbed_hal_sim
                                                 testbed_outputs
                                          PRIVATE testbed_virtual_fault_spec PkgConfig::HTTPLIB
                                                  fmt::fmt testbed_warnings)
# Not in a unity batch (TESTBED_UNITY_BUILD): cpp-httplib includes <resolv.h>, whose `_res`
# macro breaks the Eigen headers of any file after it in the batch.
set_source_files_properties(virtual_abb_controller.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
