# Backend `replay`: a recorded run's log.csv played back as the devices' states (the log reader,
# the columns each device reads, the devices, the checks and factories of its registry row).
# replay_config.h is header only: the scenario schema includes it for the section's keys.
add_library(testbed_hal_replay STATIC replay_log.cc replay_columns.cc replay_devices.cc
                                      replay_backend.cc)
target_link_libraries(testbed_hal_replay PUBLIC testbed_hal
                                         PRIVATE fmt::fmt testbed_warnings)
