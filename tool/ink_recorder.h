#pragma once
// Records where the pen puts ink: every sample where the tip presses on the paper (contact
// force above a threshold), as ink.csv (stroke,t,x,y,z,force; robot base frame, m, s, N), and
// the strokes for the paper image and the renderer.
//
// A stroke ends when the pen is off the paper for two samples in a row. A single sample off is
// a contact hop shorter than one control period (the sliding tip vibrates on the stiff paper;
// at 30 mm/s a hop of one 1 ms physics step skips 30 um): the line does not break there, the
// sample is left out and counted (single_sample_dropouts), so a hop is visible, never hidden.
#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <vector>

#include "outputs/async_csv_writer.h"
#include "outputs/paper_image.h"
#include "scenario/scenario.h"

namespace testbed::tool {

// The width of the line the pen leaves on the paper (a 0.8 mm fineliner): the stroke width of
// paper.png and of the ink in the renderer, wherever the ink was recorded (a run, the virtual
// UR). Drawn, not measured: the recorder keeps the tip's path only.
inline constexpr double kPenWidth_m = 0.0008;

struct InkSample {
  int stroke;
  double t_s;
  Eigen::Vector3d p_base_m;
  double force_N;
};

class InkRecorder {
 public:
  // csv may be empty: then nothing is written (tests, or no ink output wanted).
  InkRecorder(const scenario::PaperConfig& paper, const std::filesystem::path& csv,
              double contact_threshold_N = 0.05);

  void add(double t_s, const Eigen::Vector3d& p_tip_base_m, double contact_force_N);
  // Writes out what is queued; a failed write does not throw: failure() says what failed.
  void flush();
  // The ink log's first failed write (file and error); empty while none, or with no file.
  std::string failure() const { return csv_ && csv_->failed() ? csv_->failure() : std::string(); }

  const std::vector<InkSample>& samples() const { return samples_; }
  // The tool force above which the pen counts as pressing (inking) the paper.
  double contact_threshold_N() const { return threshold_N_; }
  int stroke_count() const { return stroke_ + 1; }
  int single_sample_dropouts() const { return dropouts_; }
  // Strokes in the paper frame (origin at the sheet's centre, x along the paper).
  std::vector<outputs::Stroke> strokes_on_paper() const;
  // Paper-frame point of a base-frame point.
  Eigen::Vector2d to_paper(const Eigen::Vector3d& p_base_m) const;
  outputs::PaperGeometry paper_geometry() const;

 private:
  Eigen::Isometry3d X_base_paper_;
  outputs::PaperGeometry geometry_;
  double threshold_N_;
  std::unique_ptr<outputs::AsyncCsvWriter> csv_;  // written off the control thread
  std::vector<InkSample> samples_;
  int stroke_ = -1;
  bool in_stroke_ = false;
  int off_samples_ = 0;  // samples off the paper since the last one on it
  int dropouts_ = 0;
};

}  // namespace testbed::tool
