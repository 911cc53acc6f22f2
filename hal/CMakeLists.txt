# testbed_hal: the hardware abstraction layer's interfaces (lifecycle, arm, force sensor,
# clock, rig). Backends are separate targets below it: they depend on the interface, never
# the other way round.
add_library(testbed_hal STATIC device.cc arm.cc rig.cc)
target_include_directories(testbed_hal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_hal PUBLIC Eigen3::Eigen PRIVATE fmt::fmt testbed_warnings)

# Mock backend: commands copied to state, for tests without physics.
add_library(testbed_hal_mock STATIC mock/mock_backend.cc)
target_link_libraries(testbed_hal_mock PUBLIC testbed_hal PRIVATE testbed_warnings)

# MuJoCo backend: the only HAL code that sees sim/.
add_library(testbed_hal_sim STATIC sim/sim_backend.cc sim/sim_devices.cc sim/sim_force_sensors.cc)
target_link_libraries(testbed_hal_sim PUBLIC testbed_hal testbed_sim testbed_sensing PRIVATE fmt::fmt testbed_warnings)
