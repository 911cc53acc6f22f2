# testbed_scenario: the scenario schema (typed structs, defaults in C++) and its YAML reader.
# A device's section is its backend's own struct, header-only beside the backend
# (hal/backends/device_settings.h lists them): included, never linked.
add_library(testbed_scenario STATIC yaml_reader.cc yaml_writer.cc loader.cc json_schema.cc)
target_include_directories(testbed_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_scenario PUBLIC yaml-cpp fmt::fmt PRIVATE nlohmann_json::nlohmann_json testbed_warnings)
