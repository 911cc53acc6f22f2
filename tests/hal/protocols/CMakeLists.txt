# The protocol codecs (hal/protocols/): against byte sequences and reply lines written out from
# the robots' documents, and malformed input.
testbed_add_test(NAME protocol_rtde_test SOURCES rtde_test.cc LIBS testbed_protocol_rtde)
testbed_add_test(NAME protocol_dashboard_test SOURCES dashboard_test.cc
                 LIBS testbed_protocol_dashboard)
testbed_add_test(NAME protocol_primary_test SOURCES primary_test.cc LIBS testbed_protocol_primary)
# ABB: EGM datagrams against hand-made protocol-buffers bytes; RWS requests, JSON replies and
# digest authentication against RFC 2617's example.
testbed_add_test(NAME protocol_egm_test SOURCES egm_test.cc LIBS testbed_protocol_egm)
testbed_add_test(NAME protocol_rws_test SOURCES rws_test.cc LIBS testbed_protocol_rws)
