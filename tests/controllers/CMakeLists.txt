testbed_add_test(NAME controllers_test SOURCES trajectories_test.cc differential_ik_test.cc
                 pose_controllers_test.cc tool_frame_test.cc
                 LIBS testbed_controllers)
