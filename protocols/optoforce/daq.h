#pragma once
// The OptoForce / OnRobot OMD DAQ's binary protocol over USB serial (1,000,000 baud 8N1), for
// the 3-axis single-channel DAQ: the host's configuration frame and the sensor's 16-byte data
// frames, both big-endian with a uint16 checksum (the sum of the bytes before it). Pure bytes
// <-> structs: the backend (hal/serial), the virtual sensor (virtual/sensor) and the fuzzer
// share it. Facts from the DAQ's published serial protocol description.
#include <array>
#include <cstdint>
#include <optional>

#include "protocols/wire/byte_io.h"
#include "protocols/wire/frame_stats.h"

namespace testbed::protocols::optoforce {

using wire::Bytes;
using wire::ByteSpan;

inline constexpr int kDefaultBaud = 1000000;

// Data rate codes (the DAQ sends a frame every `code` milliseconds; 0 stops it).
enum class Speed : std::uint8_t {
  stop = 0,
  hz1000 = 1,
  hz333 = 3,
  hz100 = 10,
  hz30 = 33,
  hz10 = 100
};
double rate_hz(Speed s);  // 0 for stop
// The code for one of the DAQ's rates (1000, 333, 100, 30, 10 Hz; 0 Hz: stop); none otherwise.
std::optional<Speed> speed_for_rate_hz(double hz);

// The DAQ's low-pass filter codes, by cut-off frequency.
enum class Filter : std::uint8_t {
  none = 0,
  hz500 = 1,
  hz150 = 2,
  hz50 = 3,
  hz15 = 4,
  hz5 = 5,
  hz1_5 = 6
};
double cutoff_hz(Filter f);                             // 0 for none
std::optional<Filter> filter_for_cutoff_hz(double hz);  // 0: none

// Host -> DAQ: 170, 0, 50, 3, speed, filter, zero, checksum (uint16).
inline constexpr std::array<std::uint8_t, 4> kConfigHeader = {170, 0, 50, 3};
inline constexpr std::size_t kConfigFrameBytes = 9;
inline constexpr std::uint8_t kZeroNow = 255;  // zero: tare the sensor now; 0: keep the offset

struct Config {
  Speed speed = Speed::hz1000;
  Filter filter = Filter::hz150;
  bool zero = false;
};
Bytes encode_config(const Config& c);
// A whole 9-byte frame with a valid header, codes and checksum; none otherwise.
std::optional<Config> decode_config(ByteSpan frame);

// DAQ -> host, 3-axis single channel: 170, 7, 8, 10, uint16 sample counter, uint16 status,
// int16 Fx, Fy, Fz counts, uint16 checksum.
inline constexpr std::array<std::uint8_t, 4> kDataHeader = {170, 7, 8, 10};
inline constexpr std::size_t kDataFrameBytes = 16;

struct DataFrame {
  std::uint16_t sample_counter = 0;
  std::uint16_t status = 0;
  std::array<std::int16_t, 3> counts = {0, 0, 0};
};
Bytes encode_data(const DataFrame& f);
// Fields of a whole 16-byte frame whose header and checksum were checked (FrameScanner).
DataFrame decode_data(ByteSpan frame);

// The sum of the bytes, as the frames' checksum.
std::uint16_t checksum(ByteSpan bytes);

// Finds checksummed frames of one kind in a byte stream from a peer it does not trust: holds at
// most one frame's bytes; bytes that cannot start the header are skipped (each frame's length of
// them counts as one bad frame, "no header"); a frame whose checksum fails counts as a bad frame
// ("checksum") and the scan resumes one byte after its start, so a truncated frame followed by
// a good one loses only the truncated one.
class FrameScanner {
 public:
  FrameScanner(std::array<std::uint8_t, 4> header, std::size_t frame_bytes);
  // A byte in; true when it completed a good frame (then frame() holds it until the next push).
  bool push(std::uint8_t byte);
  ByteSpan frame() const { return {buffer_.data(), frame_bytes_}; }
  const wire::FrameStats& stats() const { return stats_; }
  std::int64_t skipped_bytes() const { return skipped_bytes_; }

 private:
  void skip(std::size_t n);
  void drop_to_header_prefix();

  std::array<std::uint8_t, 4> header_;
  std::size_t frame_bytes_;
  std::array<std::uint8_t, 32> buffer_{};
  std::size_t length_ = 0;
  bool frame_ready_ = false;
  std::int64_t skipped_bytes_ = 0;
  std::size_t skipped_since_frame_ = 0;
  bool in_bad_frame_ = false;
  wire::FrameStats stats_;
};

}  // namespace testbed::protocols::optoforce
