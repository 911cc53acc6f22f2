# render: offscreen MuJoCo rendering (OSMesa today, EGL later) and video/PNG recording.
# Depends only on third-party libraries; callers hand in raw mjModel/mjData.
add_library(testbed_render STATIC
  gl_context.cc
  ink.cc
  offscreen_renderer.cc
  paper_ink_texture.cc
  video_recorder.cc
  async_frame_writer.cc
)
target_include_directories(testbed_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_render
  PUBLIC mujoco::mujoco Eigen3::Eigen opencv_core opencv_imgproc testbed_media_io
  # OSMesa stays private: only gl_context.cc includes its header. The final executable still
  # links libOSMesa (static-library link dependencies propagate), which MuJoCo's GL loader needs
  # to find OSMesaGetProcAddress in the process.
  PRIVATE PkgConfig::OSMESA fmt::fmt testbed_warnings
)
