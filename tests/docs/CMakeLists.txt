# The docs hold what the code does: the scenario reference is the schema's output, and every
# fenced command marked runnable in README.md and docs/ runs (tests/docs/docs_commands_test.py).
add_test(NAME Docs.ScenarioReferenceIsTheSchemasOutput
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/scenario_reference.py
                 $<TARGET_FILE:testbed> ${PROJECT_SOURCE_DIR}/docs/scenario-reference.md --check)
add_test(NAME Docs.MarkedCommandsRun
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs_commands_test.py
                 $<TARGET_FILE:testbed> ${PROJECT_SOURCE_DIR})
# It runs virtual controllers paced by the wall clock: `realtime`, left out of the sanitizer run.
set_tests_properties(Docs.MarkedCommandsRun PROPERTIES TIMEOUT 300 LABELS realtime)
