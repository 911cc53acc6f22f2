#pragma once
// The benchmarks' control-loop workload: hold the start pose for a number of cycles and log 40
// values a cycle (about what the tasks log), so the loop's own cost is what is measured.
#include <optional>
#include <string>
#include <vector>

#include "tasks/control_loop.h"

namespace testbed::bench {

class HoldPlan : public tasks::CyclePlan {
 public:
  explicit HoldPlan(long cycles) : cycles_(cycles) {}
  std::vector<std::string> log_columns() const override {
    return std::vector<std::string>(40, "c");
  }
  std::optional<tasks::RunEnd> begin(hal::Rig&, const hal::ArmState& s, double) override {
    q_ = s.q_rad;
    return std::nullopt;
  }
  tasks::CycleStep step(const tasks::CycleInput& in) override {
    if (in.cycle > 1) dts.push_back(in.dt_s);  // the first dt is from the start, not a period
    tasks::CycleStep out;
    out.command = {q_, Eigen::VectorXd::Zero(q_.size())};
    return out;
  }
  void record(const tasks::CycleInput& in, const tasks::CycleStep&,
              std::vector<double>& row) override {
    row.assign(40, in.dt_s);
    row[0] = in.t_s;
    row[1] = in.tool_force_N();
  }
  std::optional<tasks::RunEnd> on_stop_request(const tasks::CycleInput&) override {
    return std::nullopt;
  }
  std::optional<tasks::RunEnd> after_cycle(const tasks::CycleInput& in) override {
    if (in.cycle >= cycles_) return tasks::RunEnd{};
    return std::nullopt;
  }
  double expected_end_s() const override { return 0.0; }
  void finish(const tasks::RunOutcome&) override {}

  std::vector<double> dts;  // measured dt of every cycle after the first

 private:
  long cycles_;
  Eigen::VectorXd q_;
};

}  // namespace testbed::bench
