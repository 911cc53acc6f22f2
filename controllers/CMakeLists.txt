# testbed_controllers: control laws as plain classes (update(...) -> command), no I/O.
# Depends only on kinematics; never on hal/ or sim/.
add_library(testbed_controllers STATIC pose_tracker.cc differential_ik.cc joint_trajectory.cc cartesian_path.cc tool_frame.cc ik_controller.cc resolved_rate.cc jacobian_transpose.cc)
target_include_directories(testbed_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_controllers PUBLIC testbed_kinematics PRIVATE testbed_warnings)
add_subdirectory(force)
