# testbed_protocol_primary: UR's primary/secondary client interface (TCP 30001/30002) framing,
# version message and robot state, both directions (the virtual controller encodes, clients
# decode). Pure functions: no sockets, threads or clocks.
add_library(testbed_protocol_primary STATIC package.cc version_message.cc robot_state.cc
                                            urscript.cc)
target_include_directories(testbed_protocol_primary PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_protocol_primary PRIVATE testbed_warnings)
