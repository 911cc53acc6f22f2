# testbed_tasks: joins controllers to the HAL (plans, the control loop, safety, ink metrics).
# Sees the HAL interface only, never a backend or sim/.
add_library(testbed_tasks STATIC motion_plan.cc lines_plan.cc
                                 parallel_lines.cc line_metrics.cc safety_monitor.cc control_loop.cc
                                 task_runner.cc phase_executor.cc ink_metrics.cc tracker_factory.cc
                                 teach.cc force_reference.cc force_controller_factory.cc
                                 force_task.cc force_metrics.cc force_log.cc
                                 fingerprint_program.cc fingerprint_task.cc
                                 linear_plant_run.cc image_plan.cc)
# The task registry (task.type -> check, plan, run, metrics, outputs) and its rows.
target_sources(testbed_tasks PRIVATE task_registry.cc pose_tasks.cc pose_task_metrics.cc
                                     drawing_outputs.cc force_run.cc fingerprint_run.cc
                                     sensor_model_params.cc)
# The press along the tool axis that force_task.cc and fingerprint_task.cc share.
target_sources(testbed_tasks PRIVATE tool_axis_press.cc)
target_include_directories(testbed_tasks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_tasks PUBLIC testbed_tool testbed_controllers testbed_force_control testbed_hal
                                           testbed_sensing
                                           testbed_scenario testbed_outputs testbed_analysis
                                           testbed_drawing nlohmann_json::nlohmann_json
                                           PRIVATE testbed_sysid fmt::fmt testbed_warnings)
# Not in a unity batch (TESTBED_UNITY_BUILD): linear_plant_run.cc's file-local helpers;
# force_task.cc's Plan holds a file-local type, which GCC warns about (-Wsubobject-linkage) once
# the file is included into another.
set_source_files_properties(linear_plant_run.cc force_task.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
