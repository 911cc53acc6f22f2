testbed_add_test(NAME hal_test SOURCES lifecycle_test.cc mock_backend_test.cc sim_backend_test.cc
                 realtime_test.cc
                 sim_force_sensors_test.cc
                 LIBS testbed_hal_mock testbed_hal_sim testbed_controllers)
# How a robot link's fault becomes its devices' errors (hal/link_fault.h), shared by ur and abb.
testbed_add_test(NAME hal_link_fault_test SOURCES link_fault_test.cc LIBS testbed_hal)
testbed_add_test(NAME hal_ur_test SOURCES ur/ur_clients_test.cc LIBS testbed_hal_ur testbed_net)
# Not in a unity batch (TESTBED_UNITY_BUILD): file-local helpers named as a neighbour's.
set_source_files_properties(realtime_test.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
testbed_add_test(NAME hal_backends_test SOURCES backend_registry_test.cc
                 LIBS testbed_hal_backends testbed_kinematics)
add_subdirectory(replay)
# The capture tool of the `command` fingerprint sensor: a tied child, killed with its group.
testbed_add_test(NAME hal_command_test SOURCES command/command_fingerprint_sensor_test.cc
                 LIBS testbed_hal_command)
