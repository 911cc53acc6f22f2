# testbed_tool: the tool on the flange as the software knows it from the scenario (its rest tip
# and spring: ToolModel) and what a pen tool leaves on the paper (InkRecorder: ink.csv and the
# strokes). Below both the task layer and the virtual UR, which measures what its physics drew
# with the same recorder: no hal/, no controllers, no tasks.
add_library(testbed_tool STATIC tool_model.cc ink_recorder.cc)
target_include_directories(testbed_tool PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_tool PUBLIC Eigen3::Eigen testbed_scenario testbed_outputs
                                   PRIVATE testbed_warnings)
