# testbed_kinematics: robot kinematics on Eigen. Bottom layer: depends on nothing of ours.
add_library(testbed_kinematics STATIC ik_angles.cc dh_chain.cc robots.cc se3.cc poe_chain.cc ur5_ik.cc
                                        manipulability.cc irb120_ik.cc ur5_fast.cc irb120_fast.cc)
target_include_directories(testbed_kinematics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_kinematics PUBLIC Eigen3::Eigen PRIVATE testbed_warnings)
# Not in a unity batch (TESTBED_UNITY_BUILD): the IRB120's fast chain and IK use the same
# file-local names as the UR5's (G, kPi, branch_index, set_status).
set_source_files_properties(irb120_fast.cc irb120_ik.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
