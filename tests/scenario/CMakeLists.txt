testbed_add_test(NAME scenario_test SOURCES scenario_test.cc yaml_writer_test.cc fuzz_regression_test.cc
                 devices_config_test.cc
                 LIBS testbed_scenario)

# `testbed schema` is a valid JSON Schema that accepts every shipped scenario and rejects bad
# ones (Debian's python3-jsonschema; /usr/bin/python3 is the Python those packages are for).
add_test(NAME Schema.ValidJsonSchemaAcceptsShippedScenariosRejectsBadOnes
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/check-schema.py
                 $<TARGET_FILE:testbed> ${PROJECT_SOURCE_DIR})
