# testbed_sweep: parameter sweeps (many runs of one scenario): the sweep file, its plan of runs,
# the local process runner, the Slurm batch script and the collected table and report. Runs
# are child processes of the testbed binary, so nothing here links the robot code.
add_library(testbed_sweep STATIC sweep_file.cc sweep_plan.cc run_record.cc run_lock.cc
                                 local_runner.cc sweep_progress.cc validation_progress.cc
                                 slurm_script.cc slurm_submit.cc collector.cc)
target_include_directories(testbed_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_sweep PUBLIC testbed_scenario yaml-cpp
                                    PRIVATE testbed_report testbed_child_process testbed_analysis
                                            nlohmann_json::nlohmann_json fmt::fmt testbed_warnings)
