#pragma once
// Step-response metrics of a sampled response (MATLAB stepinfo style), for a step from y0 to
// y_final applied at t_step_s. With S = y_final - y0 and the normalised response
// n(t) = (y(t) - y0) / S (so the definitions hold for steps of either sign):
//   rise_time_10_90_s  t(n first reaches 0.9) - t(n first reaches 0.1)     [stepinfo default]
//   rise_time_5_95_s   t(n first reaches 0.95) - t(n first reaches 0.05)
//                      (the 0.9 / 0.95 crossings are searched after the 0.1 / 0.05 ones).
//                      Crossing instants are linearly interpolated between samples.
//   overshoot_percent  100 max(0, max n - 1)                (of the step size)
//   undershoot_percent 100 max(0, -min n)                   (moving the wrong way first)
//   peak, peak_time_s  max |y - y0| sample (value in y units) and its time
//   settling_time_5_s  time from t_step_s to the first sample after the last one with
//   settling_time_2_s  |y - y_final| > tol |S| + noise_band, tol = 5 % / 2 %. Measured from the
//                      step, like stepinfo (not from the first entry into the band).
//   steady_state_error y_final - mean(y over the last tail_fraction of the record)
// All metrics are relative to the given y_final (the reference), so a steady-state offset
// shows as steady_state_error and can keep the response from settling. Metrics that are not
// reached are NaN (e.g. never reaching 90 %, or still outside the band at the last sample).
// Noise: crossings and the band test use the response after an optional centred moving average
// of smoothing_window samples (odd; 1 = none; zero phase, but it rounds corners and so
// biases crossing times slightly: keep window * dt well below the rise time), and the band can be
// widened by noise_band (y units, e.g. 3 sigma) so that noise alone does not count as "not
// settled". Peak and overshoot use the smoothed response too (a raw-noise peak is noise, not
// overshoot). Samples before t_step_s are ignored.
#include <vector>

namespace testbed::analysis {

struct StepMetricsOptions {
  double t_step_s = 0.0;       // instant of the step (samples before it are ignored)
  int smoothing_window = 1;    // centred moving average, odd, >= 1
  double noise_band = 0.0;     // added to the settling bands (y units)
  double tail_fraction = 0.1;  // share of the record for the steady-state mean
};

struct StepMetrics {
  double rise_time_10_90_s = 0.0;
  double rise_time_5_95_s = 0.0;
  double overshoot_percent = 0.0;
  double undershoot_percent = 0.0;
  double peak = 0.0;
  double peak_time_s = 0.0;
  double settling_time_5_s = 0.0;
  double settling_time_2_s = 0.0;
  double steady_state_error = 0.0;
  double steady_state_value = 0.0;
};

// t: sample times (s, increasing), y: samples (same size >= 2). Throws std::invalid_argument on
// bad input (sizes, y_final == y0, even window).
StepMetrics compute_step_metrics(const std::vector<double>& t, const std::vector<double>& y,
                                 double y0, double y_final, const StepMetricsOptions& options = {});

}  // namespace testbed::analysis
