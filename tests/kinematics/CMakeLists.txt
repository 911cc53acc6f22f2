testbed_add_test(NAME kinematics_test
                 SOURCES se3_test.cc poe_chain_test.cc ur5_ik_test.cc manipulability_test.cc
                         irb120_ik_test.cc fast_kinematics_test.cc ik_speedup_test.cc
                 LIBS testbed_kinematics)
