#pragma once
// The run's seed split into one stream per random source, so that the same scenario and seed
// give each source the same numbers whatever other sources the run has (adding a noisy sensor
// does not change the fingerprint images). Written once: the sim's sensors and the linear-model
// force run draw the same sensor noise from it.
#include <cstdint>

namespace testbed::scenario {

enum class SeedStream : std::uint32_t {
  sensor_noise = 7,  // the force sensors' chain (plate, wrist; the linear model's sensor)
  fingerprint = 13,  // the bench's synthetic fingers
};

inline std::uint32_t stream_seed(std::int64_t run_seed, SeedStream stream) {
  return static_cast<std::uint32_t>(run_seed) * 1000u + static_cast<std::uint32_t>(stream);
}

}  // namespace testbed::scenario
