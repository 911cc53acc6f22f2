# testbed_controllers: control laws as plain classes (update(...) -> command), no I/O.
# Depends only on kinematics; never on hal/ or sim/.
add_library(testbed_controllers STATIC differential_ik.cc joint_trajectory.cc cartesian_path.cc)
target_include_directories(testbed_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_controllers PUBLIC testbed_kinematics PRIVATE testbed_warnings)
