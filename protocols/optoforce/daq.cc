#include "protocols/optoforce/daq.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace testbed::protocols::optoforce {

namespace {

constexpr Speed kSpeeds[] = {Speed::stop,  Speed::hz1000, Speed::hz333,
                             Speed::hz100, Speed::hz30,   Speed::hz10};
constexpr Filter kFilters[] = {Filter::none, Filter::hz500, Filter::hz150, Filter::hz50,
                               Filter::hz15, Filter::hz5,   Filter::hz1_5};

void put_checksum(Bytes& out) {
  wire::ByteWriter w(out);
  w.put<std::uint16_t>(checksum(out));
}

}  // namespace

double rate_hz(Speed s) {
  // The code is the period in milliseconds; the DAQ's manual rounds 1000/3 and 1000/33 to
  // "333 Hz" and "30 Hz".
  const auto code = static_cast<std::uint8_t>(s);
  return code == 0 ? 0.0 : 1000.0 / code;
}

std::optional<Speed> speed_for_rate_hz(double hz) {
  for (Speed s : kSpeeds) {
    const double r = rate_hz(s);
    // The nominal figures (333, 30) are within 1.1 % of the exact 1000/code.
    if ((r == 0.0 && hz == 0.0) || (r > 0.0 && std::abs(hz - r) <= 0.011 * r)) return s;
  }
  return std::nullopt;
}

double cutoff_hz(Filter f) {
  switch (f) {
    case Filter::none:
      return 0.0;
    case Filter::hz500:
      return 500.0;
    case Filter::hz150:
      return 150.0;
    case Filter::hz50:
      return 50.0;
    case Filter::hz15:
      return 15.0;
    case Filter::hz5:
      return 5.0;
    case Filter::hz1_5:
      return 1.5;
  }
  return 0.0;
}

std::optional<Filter> filter_for_cutoff_hz(double hz) {
  for (Filter f : kFilters) {
    if (cutoff_hz(f) == hz) return f;
  }
  return std::nullopt;
}

std::uint16_t checksum(ByteSpan bytes) {
  std::uint32_t sum = 0;
  for (std::uint8_t b : bytes) sum += b;
  return static_cast<std::uint16_t>(sum);
}

Bytes encode_config(const Config& c) {
  Bytes out(kConfigHeader.begin(), kConfigHeader.end());
  out.push_back(static_cast<std::uint8_t>(c.speed));
  out.push_back(static_cast<std::uint8_t>(c.filter));
  out.push_back(c.zero ? kZeroNow : 0);
  put_checksum(out);
  return out;
}

std::optional<Config> decode_config(ByteSpan frame) {
  if (frame.size() != kConfigFrameBytes) return std::nullopt;
  if (!std::equal(kConfigHeader.begin(), kConfigHeader.end(), frame.begin())) return std::nullopt;
  wire::ByteReader r(frame.subspan(kConfigFrameBytes - 2));
  if (r.get<std::uint16_t>() != checksum(frame.first(kConfigFrameBytes - 2))) return std::nullopt;
  Config c;
  const std::uint8_t speed = frame[4], filter = frame[5], zero = frame[6];
  const auto s = std::find_if(std::begin(kSpeeds), std::end(kSpeeds),
                              [&](Speed v) { return static_cast<std::uint8_t>(v) == speed; });
  const auto f = std::find_if(std::begin(kFilters), std::end(kFilters),
                              [&](Filter v) { return static_cast<std::uint8_t>(v) == filter; });
  if (s == std::end(kSpeeds) || f == std::end(kFilters)) return std::nullopt;
  if (zero != 0 && zero != kZeroNow) return std::nullopt;
  c.speed = *s;
  c.filter = *f;
  c.zero = zero == kZeroNow;
  return c;
}

Bytes encode_data(const DataFrame& f) {
  Bytes out(kDataHeader.begin(), kDataHeader.end());
  wire::ByteWriter w(out);
  w.put<std::uint16_t>(f.sample_counter);
  w.put<std::uint16_t>(f.status);
  for (std::int16_t c : f.counts) w.put<std::int16_t>(c);
  put_checksum(out);
  return out;
}

DataFrame decode_data(ByteSpan frame) {
  wire::ByteReader r(frame);
  r.skip(kDataHeader.size());
  DataFrame f;
  f.sample_counter = r.get<std::uint16_t>();
  f.status = r.get<std::uint16_t>();
  for (std::int16_t& c : f.counts) c = r.get<std::int16_t>();
  return f;
}

FrameScanner::FrameScanner(std::array<std::uint8_t, 4> header, std::size_t frame_bytes)
    : header_(header), frame_bytes_(std::clamp<std::size_t>(frame_bytes, 6, 32)) {}

void FrameScanner::skip(std::size_t n) {
  std::memmove(buffer_.data(), buffer_.data() + n, length_ - n);
  length_ -= n;
  skipped_bytes_ += static_cast<std::int64_t>(n);
  if (in_bad_frame_) return;  // the rest of a frame already counted as bad
  skipped_since_frame_ += n;
  // Garbage without a header is bad frames too, or a stream of noise would never be a fault.
  while (skipped_since_frame_ >= frame_bytes_) {
    skipped_since_frame_ -= frame_bytes_;
    stats_.count_bad("no header");
  }
}

void FrameScanner::drop_to_header_prefix() {
  // The shortest drop after which the buffer starts as the header does.
  std::size_t drop = 0;
  while (drop < length_) {
    const std::size_t n = std::min(length_ - drop, header_.size());
    if (std::equal(buffer_.begin() + static_cast<std::ptrdiff_t>(drop),
                   buffer_.begin() + static_cast<std::ptrdiff_t>(drop + n), header_.begin())) {
      break;
    }
    ++drop;
  }
  if (drop > 0) skip(drop);
}

bool FrameScanner::push(std::uint8_t byte) {
  if (frame_ready_) {
    length_ = 0;
    frame_ready_ = false;
  }
  buffer_[length_++] = byte;
  drop_to_header_prefix();
  if (length_ < frame_bytes_) return false;
  const ByteSpan whole(buffer_.data(), frame_bytes_);
  wire::ByteReader r(whole.subspan(frame_bytes_ - 2));
  if (r.get<std::uint16_t>() == checksum(whole.first(frame_bytes_ - 2))) {
    stats_.count_good();
    skipped_since_frame_ = 0;
    frame_ready_ = true;
    return true;
  }
  stats_.count_bad("checksum");
  // The frame's own bytes are not garbage to count again: resume one byte after its start.
  in_bad_frame_ = true;
  skip(1);
  drop_to_header_prefix();
  in_bad_frame_ = false;
  skipped_since_frame_ = 0;
  return false;
}

}  // namespace testbed::protocols::optoforce
