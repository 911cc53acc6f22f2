#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace testbed::render {

// Ink colour (RGBA, 0-1): dark blue, almost black, like a ballpoint pen. Shared by the decor geoms
// and the paper texture so both paths show the same ink.
inline constexpr float kInkRgba[4] = {0.05f, 0.07f, 0.30f, 1.0f};

// One straight stroke of pen ink, in the world frame W, metres. from_W/to_W should lie on the
// paper surface: the stroke is drawn as a capsule whose axis is that line, so its upper half shows
// above the paper and nothing has to guess the paper's height or normal.
struct InkSegment {
  Eigen::Vector3d from_W;
  Eigen::Vector3d to_W;
  double width_m = 0.0;
};

// What happened to the ink of one frame when it did not fit into the scene's free geoms.
struct InkStats {
  std::size_t requested = 0;  // segments handed in
  std::size_t drawn = 0;      // capsules added to the scene
  std::size_t merged = 0;     // segments absorbed into a longer, nearly collinear one
  std::size_t dropped = 0;    // oldest segments left out because even merging did not suffice
};

// How a segment is drawn. Capsules have round ends, so polylines join without notches at turns;
// boxes (square cross-section) cost about a fifth of the render time of a capsule under OSMesa
// because MuJoCo draws a capsule as a cylinder plus two finely tessellated hemispheres.
enum class InkShape { kCapsule, kBox };

// Reduces chronological ink (oldest first) to at most max_segments segments.
//
// Always merges runs of connected, same-width, nearly collinear segments whose merged chord is off
// by at most 5% of the stroke width (invisible, and every geom saved is a draw call saved). If the
// ink still does not fit, the tolerance doubles until it does. Only if disconnected strokes alone
// exceed the budget are the OLDEST segments dropped, so the pen's latest ink always shows.
// Fills *stats when not null.
std::vector<InkSegment> fit_ink_to_budget(std::span<const InkSegment> ink, std::size_t max_segments,
                                          InkStats* stats);

// Turns one segment into a dark-blue decor geom of the given shape.
void make_ink_geom(const InkSegment& segment, InkShape shape, mjvGeom* geom);

}  // namespace testbed::render
