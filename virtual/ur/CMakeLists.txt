# The UR dashboard server's state and replies (no sockets: the server loop owns those).
add_library(testbed_virtual_ur_dashboard STATIC dashboard_logic.cc)
target_include_directories(testbed_virtual_ur_dashboard PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_virtual_ur_dashboard PUBLIC testbed_protocol_dashboard
                                                   PRIVATE testbed_warnings)

# The virtual UR controller: the MuJoCo UR5 cell behind RTDE, the dashboard and the script
# ports. Uses sim/ the way the sim backend does (through hal/sim), and tool/'s ink recorder to
# measure what the physics drew (the task layer is above it: never linked here).
add_library(testbed_virtual_ur STATIC motion_interpreter.cc output_fields.cc rtde_server.cc
                                      connection_pool.cc printable_text.cc
                                      fault_plan.cc virtual_ur_controller.cc
                                      virtual_ur_servers.cc)
target_include_directories(testbed_virtual_ur PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_virtual_ur PUBLIC testbed_virtual_ur_dashboard testbed_net
                                                testbed_protocol_rtde testbed_protocol_urscript
                                                testbed_protocol_primary testbed_hal_sim
                                                testbed_tool testbed_outputs
                                         PRIVATE testbed_virtual_fault_spec fmt::fmt
                                                 testbed_warnings)
