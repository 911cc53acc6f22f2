# testbed_runner: the testbed as a library (runner/run_scenario.h): a scenario loaded and checked,
# its rig assembled, its task (tasks/task_registry.h) run, its outputs written; no printing.
# Below app/ (the command line), above tasks/, the HAL backends, sim/ and render/.
add_library(testbed_runner STATIC cell.cc prepared_run.cc render_observer.cc run_metrics.cc
                                  run_scenario.cc)
target_include_directories(testbed_runner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(testbed_runner PRIVATE
                           TESTBED_SOURCE_MODELS_DIR="${TESTBED_MODELS_DIR}")
target_link_libraries(testbed_runner PUBLIC testbed_tasks testbed_hal_backends testbed_render
                                            testbed_report nlohmann_json::nlohmann_json
                                     PRIVATE testbed_sim fmt::fmt testbed_warnings)
