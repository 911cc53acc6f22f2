# The protocol codecs (hal/protocols/): against byte sequences and reply lines written out from
# the robots' documents, and malformed input.
testbed_add_test(NAME protocol_rtde_test SOURCES rtde_test.cc LIBS testbed_protocol_rtde)
testbed_add_test(NAME protocol_dashboard_test SOURCES dashboard_test.cc
                 LIBS testbed_protocol_dashboard)
testbed_add_test(NAME protocol_primary_test SOURCES primary_test.cc LIBS testbed_protocol_primary)
testbed_add_test(NAME protocol_serial_sensors_test SOURCES arduino_test.cc optoforce_test.cc
                 LIBS testbed_protocol_arduino testbed_protocol_optoforce)
