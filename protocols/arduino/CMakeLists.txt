# Seed 2's Arduino force sensor: the 't' request and the force line (pure bytes <-> values);
# used by hal/serial (host), virtual/sensor (device) and the fuzzer.
add_library(testbed_protocol_arduino STATIC force_line.cc)
target_include_directories(testbed_protocol_arduino PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_protocol_arduino PRIVATE testbed_warnings)
