#pragma once
// `testbed force-study`: seed 2's whole evaluation in one command, in sim.
//   1. the closed-loop identification experiment (random force steps, PID) and the ARX/ARMAX
//      order search on its record -> <out>/identification/
//   2. the 0 -> 5 N step with each controller at 50 Hz (thesis Table 3.1 conditions: noise
//      variance 0.01 N^2, one sample of delay); LQG and MPC designed on the identified ARX model
//   3. the same at 250 Hz (ABB EGM), the 0.1 Hz square wave, and a 10x span of contact stiffness
//      with unchanged gains
//   4. <out>/report.html, force_table.md/.csv, step_overlay and rls_convergence plots.
// Every run is an ordinary run folder (<out>/runs/<name>/) with its own report.
#include <filesystem>

namespace testbed::app {

struct ForceStudyRequest {
  std::filesystem::path scenarios_dir = "scenarios";
  std::filesystem::path out_dir = "renders/force_study";
};

int force_study_command(const ForceStudyRequest& request);

}  // namespace testbed::app
