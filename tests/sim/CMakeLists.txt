testbed_add_test(NAME sim_test SOURCES world_test.cc LIBS testbed_sim testbed_kinematics)
