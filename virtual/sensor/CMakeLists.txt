# `testbed virtual sensor`: a pty that answers as seed 2's Arduino or an OptoForce DAQ, with a
# scripted force and injected faults.
add_library(testbed_virtual_sensor STATIC force_profile.cc virtual_sensor.cc)
target_include_directories(testbed_virtual_sensor PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_virtual_sensor PUBLIC testbed_net testbed_protocol_arduino
                                                    testbed_protocol_optoforce
                                             PRIVATE testbed_virtual_fault_spec testbed_outputs fmt::fmt
                                                     testbed_warnings)
