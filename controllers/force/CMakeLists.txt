# testbed_force_control: force controllers along the tool axis (PID, adaptive impedance with RLS,
# LQG, MPC) as plain classes (update(measurement, reference, dt) -> command), no I/O, no clock.
# Eigen only; never hal/ or sim/.
add_library(testbed_force_control STATIC force_types.cc pid.cc impedance_rls.cc
                                         discrete_model.cc dare.cc lqg.cc dual_gradient_qp.cc
                                         mpc.cc)
target_include_directories(testbed_force_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_force_control PUBLIC Eigen3::Eigen PRIVATE testbed_warnings)
