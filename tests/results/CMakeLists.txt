# The deterministic result tables of README.md and docs/ (tools/results_tables.py, `make results`).

# The committed tables against what their commands give now: the five fingerprint programs, the
# three UR5 lines runs and the force study, headless (about 15 s on 2 cores). It fails naming the
# table, row, column, committed value and value now of every sim figure that differs beyond the
# committed rounding (timings are never checked). Not in the sanitizer build: the same commands
# run there in their own tests, and an -O1 build need not reproduce -O2's last bits.
if(NOT TESTBED_SANITIZE)
  add_test(NAME ResultsDrift.CommittedSimFiguresMatchTheirCommands
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/results_tables.py
                   --run $<TARGET_FILE:testbed> --check --root ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/drift)
  set_tests_properties(ResultsDrift.CommittedSimFiguresMatchTheirCommands PROPERTIES TIMEOUT 300)
endif()

# The checker itself, on hand-made metrics: a figure beyond its printed rounding fails, one
# within it passes, and writing leaves the rest of the page as it was.
add_test(NAME ResultsTables.FlagsOnlyFiguresBeyondTheirRounding
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/results_tables_test.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/checker)
