# The tool model against its spring law, the ink recorder against strokes written out by hand.
testbed_add_test(NAME tool_test SOURCES tool_model_test.cc ink_recorder_test.cc LIBS testbed_tool)
