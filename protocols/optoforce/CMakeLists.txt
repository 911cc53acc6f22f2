# The OptoForce / OnRobot OMD DAQ protocol: configuration and data frames with checksums and a
# resynchronising scanner (pure bytes <-> structs); used by hal/serial, virtual/sensor and the
# fuzzer.
add_library(testbed_protocol_optoforce STATIC daq.cc)
target_include_directories(testbed_protocol_optoforce PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_protocol_optoforce PRIVATE testbed_warnings)
