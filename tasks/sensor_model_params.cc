#include "tasks/sensor_model_params.h"

namespace testbed::tasks {

sensing::SensorModelParams sensor_model_params(const scenario::SensorModelConfig& c) {
  sensing::SensorModelParams p;
  p.sample_rate_hz = c.sample_rate_hz;  // 0: the backend uses the control rate
  p.gain = c.gain;
  p.bias_n = c.bias_N;
  p.noise_variance_n2 = c.noise_variance_N2;
  if (c.arduino_adc) p.adc = sensing::AdcParams::arduino();
  p.filter_window_samples = c.moving_average_window;
  p.delay_samples = c.delay_samples;
  return p;
}

}  // namespace testbed::tasks
