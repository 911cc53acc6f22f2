# testbed_drawing: a black-and-white image to pen strokes on the paper (seed 1, section 6):
# binarize, skeleton, spur pruning, strokes, placement, tour, pen joins, SVG, fidelity.
# Depends only on OpenCV (with contrib's ximgproc for thinning) and Eigen; no hal/, no sim/.
add_library(testbed_drawing STATIC
  image_input.cc
  skeleton.cc
  skeleton_graph.cc
  strokes.cc
  placement.cc
  stroke_tour.cc
  pen_joins.cc
  stroke_svg.cc
  chamfer.cc
  test_drawing.cc
  drawing_plan.cc
)
target_include_directories(testbed_drawing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(testbed_drawing PUBLIC Eigen3::Eigen opencv_core opencv_imgproc testbed_media_io PRIVATE testbed_analysis fmt::fmt testbed_warnings)
