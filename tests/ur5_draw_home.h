#pragma once
// The UR5's "home" keyframe of models/ur5_draw.xml (pen above the paper, pointing down), for
// tests that plan or track without loading the model.
#include <Eigen/Core>

namespace testbed::test_data {

inline Eigen::VectorXd ur5_draw_home_q_rad() {
  Eigen::VectorXd q(6);
  q << 2.8965934465011887, -1.4233245393762441, 2.2011200039255541, -2.3485917913442069,
      -1.570796326794897, -0.24500655347430991;
  return q;
}

}  // namespace testbed::test_data
