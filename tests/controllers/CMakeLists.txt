testbed_add_test(NAME controllers_test SOURCES trajectories_test.cc differential_ik_test.cc
                 LIBS testbed_controllers)
