#pragma once
// The plan as SVG: one path per stroke in drawing order, in millimetres on the sheet (origin
// at its top-left corner, y down, as SVG has it), for a pen plotter or a viewer.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "drawing/placement.h"

namespace testbed::drawing {

// strokes: paper frame (origin at the sheet's centre, y up), in the order they are drawn.
std::string strokes_svg(const std::vector<PaperStroke>& strokes, const Eigen::Vector2d& sheet_m,
                        double pen_width_m);
void write_strokes_svg(const std::filesystem::path& file, const std::vector<PaperStroke>& strokes,
                       const Eigen::Vector2d& sheet_m, double pen_width_m);

}  // namespace testbed::drawing
