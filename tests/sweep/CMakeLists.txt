# The sweep library's parts (file, plan, Slurm script) and `testbed sweep` end to end.
testbed_add_test(NAME sweep_test SOURCES sweep_file_test.cc sweep_plan_test.cc slurm_script_test.cc
                 local_sweep_test.cc fuzz_regression_test.cc run_record_test.cc
                 sweep_children_test.cc validation_progress_test.cc sweep_commands_test.cc
                 slurm_submit_test.cc
                 LIBS testbed_sweep nlohmann_json::nlohmann_json)
target_compile_definitions(sweep_test PRIVATE TESTBED_BINARY="$<TARGET_FILE:testbed>")
add_dependencies(sweep_test testbed)

# The same 12-run sweep through a real single-node Slurm (slurmctld + slurmd + munged started by
# the script as root, torn down after), compared row for row with the local mode's table.
# Skipped (exit 77) with the reason where Slurm cannot start.
add_test(NAME SlurmSweep.ArrayJobTableEqualsTheLocalOne
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:testbed>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmSweep.ArrayJobTableEqualsTheLocalOne PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE LABELS realtime)
