#pragma once
// One interface over the four force controllers, so a task can run any of them: the same
// update(measurement, reference, dt) -> command, plus what each has to show (RLS estimates,
// QP statistics) for logs and metrics. Pure computation, no I/O.
#include <limits>
#include <utility>

#include "controllers/force/force_types.h"
#include "controllers/force/impedance_rls.h"
#include "controllers/force/mpc.h"

namespace testbed::controllers::force {

// What a controller reports besides its command; NaN where it does not apply.
struct ForceControllerDiagnostics {
  double stiffness_estimate_N_m = std::numeric_limits<double>::quiet_NaN();  // impedance RLS
  double damping_estimate_N_s_m = std::numeric_limits<double>::quiet_NaN();
  double offset_estimate_N = std::numeric_limits<double>::quiet_NaN();
  int qp_iterations = 0;  // MPC
  bool qp_converged = true;
};

class ForceController {
 public:
  virtual ~ForceController() = default;
  virtual ForceCommand update(const ForceMeasurement& measurement, const ForceReference& reference,
                              double dt_s) = 0;
  virtual void reset() = 0;
  virtual const char* name() const = 0;  // "pid", "impedance_rls", "lqg", "mpc"
  virtual ForceControllerDiagnostics diagnostics() const { return {}; }
};

// Wraps one of the plain controller classes (Pid, ImpedanceRls, Lqg, Mpc).
template <class Controller>
class ForceControllerAdapter : public ForceController {
 public:
  ForceControllerAdapter(Controller controller, const char* name)
      : controller_(std::move(controller)), name_(name) {}
  ForceCommand update(const ForceMeasurement& m, const ForceReference& r, double dt_s) override {
    return controller_.update(m, r, dt_s);
  }
  void reset() override { controller_.reset(); }
  const char* name() const override { return name_; }
  ForceControllerDiagnostics diagnostics() const override;
  const Controller& controller() const { return controller_; }

 private:
  Controller controller_;
  const char* name_;
};

template <class Controller>
ForceControllerDiagnostics ForceControllerAdapter<Controller>::diagnostics() const {
  return {};
}
template <>
inline ForceControllerDiagnostics ForceControllerAdapter<ImpedanceRls>::diagnostics() const {
  ForceControllerDiagnostics d;
  d.stiffness_estimate_N_m = controller_.stiffness_estimate_N_m();
  d.damping_estimate_N_s_m = controller_.damping_estimate_N_s_m();
  d.offset_estimate_N = controller_.offset_estimate_N();
  return d;
}
template <>
inline ForceControllerDiagnostics ForceControllerAdapter<Mpc>::diagnostics() const {
  ForceControllerDiagnostics d;
  d.qp_iterations = controller_.state().qp_iterations;
  d.qp_converged = controller_.state().converged;
  return d;
}

}  // namespace testbed::controllers::force
