#pragma once
// Stage 4: the pruned skeleton graph as pen strokes (polylines in image pixels), joined
// through junctions where a line goes on straight, then simplified (Douglas-Peucker).
#include <opencv2/core.hpp>
#include <vector>

#include "drawing/skeleton_graph.h"

namespace testbed::drawing {

// Pixel coordinates: x = column, y = row (down), pixel centres at integers.
using PixelStroke = std::vector<cv::Point2d>;

struct StrokeOptions {
  // Two branches meeting at a junction are drawn as one stroke when the line turns by at most
  // this there (the pen goes straight through a crossing instead of lifting).
  double max_join_turn_deg = 45.0;
  double direction_probe_px = 6.0;  // how far along a branch its direction at a node is read
};

// Every branch lands in exactly one stroke; closed chains come back to their first point.
std::vector<PixelStroke> strokes_from_graph(const SkeletonGraph& graph,
                                            const StrokeOptions& options);

// Moving average over 2 * half_window + 1 pixels along each stroke (wrapping around closed
// ones; open strokes keep their end points): takes the one-pixel staircase out of slanted
// and curved lines, so the simplified strokes turn smoothly and lie on the line's centre.
std::vector<PixelStroke> smooth_strokes(const std::vector<PixelStroke>& strokes, int half_window);

// Douglas-Peucker (cv::approxPolyDP) with the tolerance in pixels; keeps each stroke's ends.
std::vector<PixelStroke> simplify_strokes(const std::vector<PixelStroke>& strokes,
                                          double tolerance_px);

double stroke_length(const PixelStroke& stroke);

}  // namespace testbed::drawing
