#include "tool/ink_recorder.h"

namespace testbed::tool {

InkRecorder::InkRecorder(const scenario::PaperConfig& paper, const std::filesystem::path& csv,
                         double contact_threshold_N)
    : threshold_N_(contact_threshold_N) {
  X_base_paper_.setIdentity();
  X_base_paper_.translation() << paper.center_m[0], paper.center_m[1], paper.center_m[2];
  X_base_paper_.linear() = Eigen::AngleAxisd(paper.yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  geometry_ = {paper.size_m[0], paper.size_m[1]};
  if (!csv.empty()) {
    csv_ = std::make_unique<outputs::AsyncCsvWriter>(
        csv, std::vector<std::string>{"stroke", "t", "x", "y", "z", "force"});
  }
}

void InkRecorder::add(double t_s, const Eigen::Vector3d& p_tip_base_m, double contact_force_N) {
  if (contact_force_N <= threshold_N_) {
    if (in_stroke_ && ++off_samples_ >= 2) in_stroke_ = false;
    return;
  }
  if (!in_stroke_) {
    ++stroke_;
    in_stroke_ = true;
  } else if (off_samples_ > 0) {
    ++dropouts_;
  }
  off_samples_ = 0;
  samples_.push_back({stroke_, t_s, p_tip_base_m, contact_force_N});
  if (csv_) {
    csv_->row({static_cast<double>(stroke_), t_s, p_tip_base_m.x(), p_tip_base_m.y(),
               p_tip_base_m.z(), contact_force_N});
  }
}

void InkRecorder::flush() {
  if (!csv_) return;
  try {
    csv_->flush();
  } catch (const std::runtime_error&) {
    // Kept by the writer and reported through failure(): the run's end says so.
  }
}

Eigen::Vector2d InkRecorder::to_paper(const Eigen::Vector3d& p_base_m) const {
  return (X_base_paper_.inverse() * p_base_m).head<2>();
}

outputs::PaperGeometry InkRecorder::paper_geometry() const { return geometry_; }

std::vector<outputs::Stroke> InkRecorder::strokes_on_paper() const {
  std::vector<outputs::Stroke> strokes(static_cast<size_t>(std::max(0, stroke_ + 1)));
  for (const auto& s : samples_)
    strokes[static_cast<size_t>(s.stroke)].push_back(to_paper(s.p_base_m));
  return strokes;
}

}  // namespace testbed::tool
