# RTDE (UR's Real-Time Data Exchange): the package codec and the field table, bytes <-> structs
# with no sockets; used by hal/ur (client), virtual/ur (controller) and the fuzzer.
add_library(testbed_protocol_rtde STATIC rtde_codec.cc rtde_fields.cc)
target_include_directories(testbed_protocol_rtde PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_protocol_rtde PRIVATE fmt::fmt testbed_warnings)
