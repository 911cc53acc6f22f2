# force_control tests: each controller against independent plants (force_sim.h) at 50 and 250 Hz.
testbed_add_test(NAME force_control_test
                 SOURCES pid_test.cc impedance_rls_test.cc lqg_test.cc mpc_test.cc
                         stiffness_span_test.cc
                 LIBS testbed_force_control testbed_analysis)
# Not in a unity batch (TESTBED_UNITY_BUILD): file-local helpers named as a neighbour's.
set_source_files_properties(
  impedance_rls_test.cc
  lqg_test.cc
  mpc_test.cc
  stiffness_span_test.cc
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
