testbed_add_test(NAME render_test
  SOURCES ink_test.cc offscreen_renderer_test.cc video_recorder_test.cc
  LIBS testbed_render
)
