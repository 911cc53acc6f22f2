# Model tests: load the MJCF models in models/, pin their kinematics to independent DH forward
# kinematics and check the spring/contact force laws. No project robot code is linked.
testbed_add_test(NAME models_test
                 SOURCES ur5_model_test.cc irb120_model_test.cc contacts_test.cc
                 LIBS mujoco::mujoco Eigen3::Eigen)
# Not in a unity batch (TESTBED_UNITY_BUILD): file-local helpers named as a neighbour's.
set_source_files_properties(irb120_model_test.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
