#pragma once
// What a draw_image run adds to its folder: metrics.json's "drawing" section (the plan, the
// three tour orders, and the fidelity of the ink against the image's skeleton), strokes.svg
// and image.png (the picture that was drawn).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "outputs/paper_image.h"
#include "tasks/control_loop.h"
#include "tasks/image_plan.h"

namespace testbed::tasks {

// ink_on_paper: the recorder's strokes (paper frame, m); phases: the run's phase records.
nlohmann::json make_drawing_json(const ImageTarget& target,
                                 const std::vector<outputs::Stroke>& ink_on_paper,
                                 const std::vector<PhaseRecord>& phases);

void write_drawing_files(const std::filesystem::path& out_dir, const ImageTarget& target,
                         const outputs::PaperGeometry& paper, double pen_width_m);

}  // namespace testbed::tasks
