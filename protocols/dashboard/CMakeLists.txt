# testbed_protocol_dashboard: the UR Dashboard Server's text protocol (TCP 29999) as pure
# functions: mode names, reply lines for the virtual controller, reply parsers for clients.
# No sockets, threads or clocks.
add_library(testbed_protocol_dashboard STATIC modes.cc replies.cc)
target_include_directories(testbed_protocol_dashboard PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_protocol_dashboard PRIVATE testbed_warnings)
