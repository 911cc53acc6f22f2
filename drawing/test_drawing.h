#pragma once
// Images the project makes itself (no downloaded pictures): the bundled line drawing of
// scenarios/images/, and random drawings of a given number of strokes for the benchmarks.
#include <cstdint>
#include <opencv2/core.hpp>

namespace testbed::drawing {

// A 800 x 560 px black-on-white line drawing: a house, a sun with rays, a spiral, a wave, a star
// and the letters "UR5", lines 5 px wide. scenarios/images/line_drawing.png is this image.
cv::Mat make_test_drawing();

// A size x size px drawing of about `strokes` separate short lines and arcs, placed at random
// (seeded) without touching: for the planner's benchmarks.
cv::Mat make_random_drawing(int size_px, int strokes, uint32_t seed);

}  // namespace testbed::drawing
