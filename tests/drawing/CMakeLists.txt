testbed_add_test(NAME drawing_test SOURCES image_input_test.cc skeleton_test.cc strokes_test.cc
                 stroke_tour_test.cc measures_test.cc pipeline_test.cc
                 LIBS testbed_drawing testbed_media_io)
