# The protocol codecs (protocols/): against byte sequences and reply lines written out from
# the robots' documents, and malformed input.
testbed_add_test(NAME protocol_rtde_test SOURCES rtde_test.cc LIBS testbed_protocol_rtde)
testbed_add_test(NAME protocol_dashboard_test SOURCES dashboard_test.cc
                 LIBS testbed_protocol_dashboard)
testbed_add_test(NAME protocol_primary_test SOURCES primary_test.cc LIBS testbed_protocol_primary)
testbed_add_test(NAME protocol_serial_sensors_test SOURCES arduino_test.cc optoforce_test.cc
                 LIBS testbed_protocol_arduino testbed_protocol_optoforce)
# The codecs' fuzzers replayed on their seed corpora and regressions in the ordinary build (the
# fuzzer's own checks, driven by a plain main): the serial ones, and the two on the big-endian
# helpers of protocols/wire (primary, RTDE).
foreach(codec arduino optoforce primary rtde)
  add_executable(${codec}_fuzz_replay fuzz_replay_main.cc
                                      ${PROJECT_SOURCE_DIR}/fuzz/${codec}_fuzzer.cc)
  target_include_directories(${codec}_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${codec}_fuzz_replay PRIVATE testbed_protocol_${codec} testbed_warnings)
  add_test(NAME FuzzRegression.${codec}CorpusKeepsTheFuzzerInvariants
           COMMAND ${codec}_fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz ${codec})
endforeach()
# ABB: EGM datagrams against hand-made protocol-buffers bytes; RWS requests, JSON replies and
# digest authentication against RFC 2617's example.
testbed_add_test(NAME protocol_egm_test SOURCES egm_test.cc LIBS testbed_protocol_egm)
testbed_add_test(NAME protocol_rws_test SOURCES rws_test.cc LIBS testbed_protocol_rws)
# The ur backend's URScript control program against the URScript manual's functions and
# registers (its text, not a round trip through its parser).
testbed_add_test(NAME protocol_urscript_test SOURCES urscript_test.cc
                 LIBS testbed_protocol_urscript)
