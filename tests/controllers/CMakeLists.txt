testbed_add_test(NAME controllers_test SOURCES trajectories_test.cc differential_ik_test.cc
                 pose_controllers_test.cc tool_frame_test.cc
                 LIBS testbed_controllers)
# Not in a unity batch (TESTBED_UNITY_BUILD): file-local helpers named as a neighbour's.
set_source_files_properties(
  pose_controllers_test.cc
  tool_frame_test.cc
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
