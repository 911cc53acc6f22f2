testbed_add_test(NAME tasks_test SOURCES tool_model_test.cc ink_test.cc safety_monitor_test.cc lines_test.cc teach_test.cc
                 task_runner_test.cc LIBS testbed_tasks testbed_hal_mock)
