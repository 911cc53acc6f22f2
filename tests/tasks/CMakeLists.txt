testbed_add_test(NAME tasks_test SOURCES ink_metrics_test.cc safety_monitor_test.cc lines_test.cc teach_test.cc
                 task_runner_test.cc control_loop_test.cc image_plan_test.cc
                 LIBS testbed_tasks testbed_hal_mock)
# The force loop on a linear model: controllers, sensing and tasks only, no backend.
testbed_add_test(NAME linear_plant_run_test SOURCES linear_plant_run_test.cc LIBS testbed_tasks)
# Not in a unity batch (TESTBED_UNITY_BUILD): file-local helpers named as a neighbour's.
set_source_files_properties(
  control_loop_test.cc
  image_plan_test.cc
  task_runner_test.cc
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
