testbed_add_test(NAME render_test
  SOURCES ink_test.cc offscreen_renderer_test.cc paper_ink_texture_test.cc ur5_draw_ink_test.cc
          video_recorder_test.cc async_frame_writer_test.cc
  LIBS testbed_render testbed_media_io
)
# Not in a unity batch (TESTBED_UNITY_BUILD): file-local helpers named as a neighbour's.
set_source_files_properties(
  async_frame_writer_test.cc
  paper_ink_texture_test.cc
  ur5_draw_ink_test.cc
  video_recorder_test.cc
  PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
