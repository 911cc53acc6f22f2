# The `abb` backend: an ABB IRC5 (RobotWare 6) over Robot Web Services 1.0 (cpp-httplib with
# digest authentication from protocols/rws) and EGM in joint mode (UDP, protocol buffers).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_library(testbed_hal_abb STATIC rws_client.cc abb_connection.cc abb_devices.cc)
target_link_libraries(testbed_hal_abb PUBLIC testbed_hal testbed_net testbed_protocol_egm
                                             testbed_protocol_rws
                                      PRIVATE PkgConfig::HTTPLIB fmt::fmt testbed_warnings)
# Not in a unity batch (TESTBED_UNITY_BUILD): cpp-httplib includes <resolv.h>, whose `_res`
# macro breaks the Eigen headers the other files include after it.
set_source_files_properties(rws_client.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
