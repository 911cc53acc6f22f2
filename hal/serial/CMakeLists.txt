# The `serial` backend: force sensors on a serial port (seed 2's Arduino, an OptoForce DAQ).
add_library(testbed_hal_serial STATIC serial_force_sensor.cc)
target_link_libraries(testbed_hal_serial PUBLIC testbed_hal testbed_net testbed_protocol_arduino
                                                testbed_protocol_optoforce
                                         PRIVATE fmt::fmt testbed_warnings)
target_link_libraries(testbed_hal_backends PUBLIC testbed_hal_serial)
