testbed_add_test(NAME kinematics_test
                 SOURCES se3_test.cc poe_chain_test.cc ur5_ik_test.cc manipulability_test.cc
                         irb120_ik_test.cc fast_kinematics_test.cc ik_speedup_test.cc
                 LIBS testbed_kinematics)
# Not in a unity batch (TESTBED_UNITY_BUILD): file-local helpers named as a neighbour's.
set_source_files_properties(
  ik_speedup_test.cc
  irb120_ik_test.cc
  manipulability_test.cc
  ur5_ik_test.cc
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
