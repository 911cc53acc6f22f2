# testbed_hal: the hardware abstraction layer's interfaces (lifecycle, arm, force sensor,
# clock, rig). Backends are separate targets below it: they depend on the interface, never
# the other way round.
add_library(testbed_hal STATIC device.cc arm.cc rig.cc realtime_clock.cc link_fault.cc)
target_include_directories(testbed_hal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_hal PUBLIC Eigen3::Eigen Threads::Threads PRIVATE fmt::fmt testbed_warnings)

# Mock backends: commands copied to state, for tests without physics; `mock` steps on demand,
# `mock_rt` streams on its own thread (the real-time loop without hardware).
add_library(testbed_hal_mock STATIC mock/mock_backend.cc mock/stream_peer.cc
                                    mock/streaming_mock.cc)
target_link_libraries(testbed_hal_mock PUBLIC testbed_hal PRIVATE fmt::fmt testbed_warnings)

# MuJoCo backend: the only HAL code that sees sim/.
add_library(testbed_hal_sim STATIC sim/sim_backend.cc sim/sim_devices.cc sim/sim_force_sensors.cc
                                    sim/sim_fingerprint_sensor.cc)
target_link_libraries(testbed_hal_sim PUBLIC testbed_hal testbed_sim testbed_sensing PRIVATE fmt::fmt testbed_warnings)

# The backend registry: one row per backend (checks a device's section, builds the device),
# one rig from devices of several. Each backend's section type is header-only in its folder
# (hal/<backend>/<backend>_config.h), so testbed_scenario includes them without linking a backend.
add_library(testbed_hal_backends STATIC backends/backend_registry.cc backends/rig_assembly.cc
                                        backends/sim_row.cc backends/mock_rows.cc
                                        backends/ur_row.cc backends/abb_row.cc
                                        backends/command_row.cc backends/serial_row.cc
                                        backends/replay_row.cc)
target_link_libraries(testbed_hal_backends PUBLIC testbed_hal testbed_hal_sim testbed_hal_mock testbed_hal_ur
                                                  testbed_hal_abb
                                                  testbed_scenario PRIVATE fmt::fmt testbed_warnings)

# Fingerprint sensors through a vendor's capture tool run as an external program.
add_library(testbed_hal_command STATIC command/command_fingerprint_sensor.cc)
target_link_libraries(testbed_hal_command PUBLIC testbed_hal PRIVATE testbed_child_process fmt::fmt
                                                                 testbed_warnings)
target_link_libraries(testbed_hal_backends PUBLIC testbed_hal_command)

# The network backends; their transports (net/) and codecs (protocols/) are layers of their own
# below hal/ and virtual/.
add_subdirectory(ur)
add_subdirectory(serial)
add_subdirectory(abb)
# A recorded run's log.csv played back as the devices' states (no hardware, no physics).
add_subdirectory(replay)
target_link_libraries(testbed_hal_backends PUBLIC testbed_hal_replay)
