# The URScript control program of the ur backend and its register protocol (shared with the
# virtual controller, which runs the same protocol natively).
add_library(testbed_protocol_urscript STATIC control_program.cc)
target_include_directories(testbed_protocol_urscript PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_protocol_urscript PRIVATE fmt::fmt testbed_warnings)
