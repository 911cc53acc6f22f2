# Virtual robot controllers: the simulated cell served on a real robot's own protocols.

# What every virtual peer shares: the KIND@SECONDS[:ARG] fault text its command line takes, and
# (header only, packet_faults.h) the robot peers' drop and delay faults on the packets they stream.
add_library(testbed_virtual_fault_spec STATIC fault_spec.cc)
target_include_directories(testbed_virtual_fault_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_virtual_fault_spec PRIVATE fmt::fmt testbed_warnings)

add_subdirectory(ur)
add_subdirectory(sensor)
add_subdirectory(abb)
