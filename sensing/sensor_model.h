#pragma once
// Single-axis force-sensor measurement chain, applied sample by sample to a true force.
//
// The caller calls step() at update_rate_hz. The sensor samples at sample_rate_hz <=
// update_rate_hz (a phase accumulator phi += sample_rate_hz / update_rate_hz; a sample is taken
// when phi >= 1, and always on the first call) and holds its last output between samples. At
// sensor sample k, with true force f_k (the caller's value at that update):
//
//   x_k = gain f_k + bias_n + w_k,        w_k ~ N(0, noise_variance_n2)       (white, Gaussian)
//   c_k = clamp(round(zero_force_counts + counts_per_newton * x_k), 0, 2^bits - 1)   (ADC)
//   q_k = (c_k - zero_force_counts) / counts_per_newton                     (calibration)
//   a_k = (1 / W) * sum_{j=0}^{W-1} q_{k-j},  W = filter_window_samples   (moving average)
//   y_k = a_{k-D},                            D = delay_samples          (transport delay)
//
// The quantisation step is 1 / counts_per_newton = range_n / 2^bits, range_n = 2^bits /
// counts_per_newton. With quantisation disabled q_k = x_k. The ADC is an ideal mid-tread
// (rounding) quantiser; a real AVR ADC truncates, which adds a -1/2 count offset that a fitted
// calibration absorbs. The filter and the delay line start from zero (q_{k<0} = a_{k<0} = 0, as
// the Arduino's zero-initialised buffer), so the output ramps up from 0 over the first W + D
// sensor samples. W and D count sensor samples, not caller updates.
//
// Arduino defaults (thesis 3.5.2 and appendix A.3): a 10-bit ADC over 0..5 V (counts 0..1023)
// and the calibration grams = (counts - 155.7811) / 0.51620, newtons = grams / 1000 * 9.81,
// i.e. zero_force_counts = 155.7811, counts_per_newton = 0.51620 * 1000 / 9.81 = 52.620 counts/N
// (0.019004 N per count, range 2^10 / 52.620 = 19.46 N, from -2.96 N at count 0 to 16.48 N at
// count 1023). The Arduino averages 50 samples (text) or 150 (listing) at about 10 kHz.
//
// The noise is drawn from a std::mt19937 seeded by the caller, through a Marsaglia polar
// transform written here (not std::normal_distribution, whose algorithm is library specific),
// so a seed gives the same series bit for bit on every run.
#include <cstdint>
#include <random>
#include <vector>

namespace testbed::sensing {

// The Arduino strain-gauge sensor's ADC and calibration (thesis 3.5.2, appendix A.3).
inline constexpr int kArduinoAdcBits = 10;
inline constexpr double kArduinoAdcFullScaleV = 5.0;         // 0 V -> 0, 5 V -> 1023
inline constexpr double kArduinoZeroForceCounts = 155.7811;  // counts at 0 g
inline constexpr double kArduinoCountsPerGram = 0.51620;
inline constexpr double kArduinoGravityMps2 = 9.81;  // grams -> newtons: * 9.81 / 1000
inline constexpr double kArduinoCountsPerNewton =
    kArduinoCountsPerGram * 1000.0 / kArduinoGravityMps2;
inline constexpr int kArduinoFilterWindowSamples = 50;  // the text; the listing uses 150
inline constexpr double kArduinoSampleRateHz = 10000.0;
inline constexpr double kThesisNoiseVarianceN2 = 0.01;  // thesis 3.3.1 simulation

struct AdcParams {
  bool enabled = false;  // false: no quantisation
  int bits = kArduinoAdcBits;
  double zero_force_counts = kArduinoZeroForceCounts;
  double counts_per_newton = kArduinoCountsPerNewton;

  double levels() const;       // 2^bits
  double step_n() const;       // 1 / counts_per_newton
  double range_n() const;      // levels() * step_n()
  double min_force_n() const;  // force at count 0
  double max_force_n() const;  // force at count 2^bits - 1
  static AdcParams arduino();  // enabled, 10 bits, the Arduino calibration
};

struct SensorModelParams {
  double update_rate_hz = 1000.0;  // rate of step() calls
  double sample_rate_hz = 1000.0;  // sensor sample rate, 0 < sample_rate_hz <= update_rate_hz
  double gain = 1.0;               // sensitivity against the calibration the reading assumes (> 0)
  double bias_n = 0.0;
  double noise_variance_n2 = 0.0;  // >= 0; the thesis simulates 0.01
  AdcParams adc;
  int filter_window_samples = 1;  // >= 1; 1 = no filtering
  int delay_samples = 0;          // >= 0
};

// Throws std::invalid_argument naming the first invalid parameter.
void validate(const SensorModelParams& params);

class SensorModel {
 public:
  // Everything the chain remembers between steps; reset() restores the initial value.
  struct State {
    std::mt19937 rng;
    bool has_spare_normal = false;  // the polar method makes normals in pairs
    double spare_normal = 0.0;
    double sample_phase = 1.0;            // >= 1 takes a sample at the next step
    std::vector<double> filter_buffer_n;  // last W calibrated samples, ring
    std::size_t filter_index = 0;
    std::vector<double> delay_buffer_n;  // last D + 1 filter outputs, ring
    std::size_t delay_index = 0;
    double output_n = 0.0;  // held output
    std::int64_t samples_taken = 0;
    int last_adc_counts = 0;         // 0 when quantisation is disabled
    bool sampled_last_step = false;  // whether the last step() took a sensor sample
  };

  // Throws std::invalid_argument (see validate()).
  explicit SensorModel(const SensorModelParams& params, std::uint32_t seed = 5489u);

  // One caller update: the true force now, the measured force the caller sees now.
  double step(double true_force_n);
  // Whether the next step() takes a sample (and so reads its true force): the phase is known
  // ahead, so a simulator can skip computing the truth for steps that only hold.
  bool samples_on_next_step() const { return state_.sample_phase >= 1.0 - 1e-9; }
  // step() over a series, continuing from the current state.
  std::vector<double> apply(const std::vector<double>& true_force_n);
  // Back to the state after construction (same seed, empty filter and delay line).
  void reset();

  const SensorModelParams& params() const { return params_; }
  const State& state() const { return state_; }
  std::uint32_t seed() const { return seed_; }

 private:
  double standard_normal();
  double sample(double true_force_n);

  SensorModelParams params_;
  std::uint32_t seed_;
  double phase_increment_;
  double noise_stddev_n_;
  State state_;
};

}  // namespace testbed::sensing
