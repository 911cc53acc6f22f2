# The virtual robot controllers' logic (virtual/), without sockets.
testbed_add_test(NAME virtual_ur_dashboard_test SOURCES ur/dashboard_logic_test.cc
                 LIBS testbed_virtual_ur_dashboard)
# The virtual UR controller on loopback: hand-made bytes and the project's RTDE client, many
# clients one after another, and the ur backend's connection against it when its stream goes bad.
testbed_add_test(NAME virtual_ur_test SOURCES ur/virtual_ur_test.cc ur/motion_interpreter_test.cc
                                              ur/virtual_ur_sessions_test.cc
                                              ur/ur_connection_faults_test.cc
                 LIBS testbed_virtual_ur testbed_hal_ur testbed_app)
# The virtual IRC5 on loopback: hand-made HTTP (digest computed by hand) and EGM datagrams.
testbed_add_test(NAME virtual_abb_test SOURCES abb/virtual_abb_test.cc
                 LIBS testbed_virtual_abb testbed_app)
# The fault text every virtual peer takes (KIND@SECONDS[:ARG]), without a peer.
testbed_add_test(NAME virtual_fault_spec_test SOURCES fault_spec_test.cc
                 LIBS testbed_virtual_fault_spec)
# The robot peers' drop and delay faults on their packets (virtual/packet_faults.h).
testbed_add_test(NAME virtual_packet_faults_test SOURCES packet_faults_test.cc
                 LIBS testbed_virtual_ur testbed_virtual_abb)
# The dashboard fuzzer replayed on its seeds and regressions in the ordinary build (its own
# checks, through tests/protocols' plain main). It loads programs from fuzz/corpus/dashboard
# relative to the repository root, as the fuzzer runs there.
add_executable(dashboard_fuzz_replay ${PROJECT_SOURCE_DIR}/tests/protocols/fuzz_replay_main.cc
                                     ${PROJECT_SOURCE_DIR}/fuzz/dashboard_fuzzer.cc)
target_include_directories(dashboard_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dashboard_fuzz_replay PRIVATE testbed_virtual_ur_dashboard testbed_warnings)
add_test(NAME FuzzRegression.dashboardCorpusKeepsTheFuzzerInvariants
         COMMAND dashboard_fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz dashboard
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
