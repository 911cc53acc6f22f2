// The OptoForce DAQ frames from bytes written out by hand (header, fields big-endian, the
// checksum summed by hand), and the scanner's resynchronisation after garbage, a corrupted
// checksum and a truncated frame.
#include <gtest/gtest.h>

#include <vector>

#include "protocols/optoforce/daq.h"

namespace testbed::protocols::optoforce {
namespace {

// Counter 0x0102, status 0, Fx = 100 (0x0064), Fy = -2 (0xFFFE), Fz = 1000 (0x03E8).
// Sum: 170+7+8+10 + 1+2 + 0+0 + 0+100 + 255+254 + 3+232 = 1042 = 0x0412.
const Bytes kFrame = {170,  7,    8,    10,   0x01, 0x02, 0x00, 0x00,
                      0x00, 0x64, 0xFF, 0xFE, 0x03, 0xE8, 0x04, 0x12};

std::vector<DataFrame> scan(FrameScanner& s, const Bytes& bytes) {
  std::vector<DataFrame> out;
  for (std::uint8_t b : bytes) {
    if (s.push(b)) out.push_back(decode_data(s.frame()));
  }
  return out;
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

TEST(OptoForceConfig, EncodesTheHandMadeFrame) {
  // 1000 Hz (1), 150 Hz filter (2), zero (255): sum 170+0+50+3+1+2+255 = 481 = 0x01E1.
  EXPECT_EQ(encode_config({Speed::hz1000, Filter::hz150, true}),
            (Bytes{170, 0, 50, 3, 1, 2, 255, 0x01, 0xE1}));
  // 100 Hz (10), no filter, keep: 170+50+3+10 = 233.
  EXPECT_EQ(encode_config({Speed::hz100, Filter::none, false}),
            (Bytes{170, 0, 50, 3, 10, 0, 0, 0x00, 0xE9}));
}

TEST(OptoForceConfig, DecodesItsOwnAndRefusesBadOnes) {
  const auto c = decode_config(Bytes{170, 0, 50, 3, 1, 2, 255, 0x01, 0xE1});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->speed, Speed::hz1000);
  EXPECT_EQ(c->filter, Filter::hz150);
  EXPECT_TRUE(c->zero);
  EXPECT_FALSE(decode_config(Bytes{170, 0, 50, 3, 1, 2, 255, 0x01, 0xE2}));  // checksum
  EXPECT_FALSE(decode_config(Bytes{170, 0, 50, 3, 7, 2, 255, 0x01, 0xE7}));  // speed code 7
  EXPECT_FALSE(decode_config(Bytes{170, 0, 50, 3, 1, 2, 255, 0x01}));        // short
}

TEST(OptoForceCodes, RatesAndCutoffs) {
  EXPECT_EQ(speed_for_rate_hz(1000.0), Speed::hz1000);
  EXPECT_EQ(speed_for_rate_hz(333.0), Speed::hz333);
  EXPECT_EQ(speed_for_rate_hz(30.0), Speed::hz30);
  EXPECT_EQ(speed_for_rate_hz(10.0), Speed::hz10);
  EXPECT_FALSE(speed_for_rate_hz(500.0));
  EXPECT_DOUBLE_EQ(rate_hz(Speed::hz100), 100.0);
  EXPECT_EQ(filter_for_cutoff_hz(1.5), Filter::hz1_5);
  EXPECT_EQ(filter_for_cutoff_hz(0.0), Filter::none);
  EXPECT_FALSE(filter_for_cutoff_hz(200.0));
}

TEST(OptoForceData, EncodesAndDecodesTheHandMadeFrame) {
  DataFrame f;
  f.sample_counter = 0x0102;
  f.counts = {100, -2, 1000};
  EXPECT_EQ(encode_data(f), kFrame);
  FrameScanner s(kDataHeader, kDataFrameBytes);
  const auto frames = scan(s, kFrame);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].sample_counter, 0x0102);
  EXPECT_EQ(frames[0].counts[0], 100);
  EXPECT_EQ(frames[0].counts[1], -2);
  EXPECT_EQ(frames[0].counts[2], 1000);
  EXPECT_EQ(s.stats().good, 1);
  EXPECT_EQ(s.stats().bad, 0);
}

TEST(OptoForceScanner, ACorruptedChecksumIsSkippedAndCounted) {
  Bytes bad = kFrame;
  bad[9] ^= 0x01;  // Fx 100 -> 101: the sum no longer matches
  FrameScanner s(kDataHeader, kDataFrameBytes);
  const auto frames = scan(s, cat({bad, kFrame}));
  ASSERT_EQ(frames.size(), 1u);  // only the good one: the bad one never became a force
  EXPECT_EQ(frames[0].counts[0], 100);
  EXPECT_EQ(s.stats().bad, 1);
  EXPECT_STREQ(s.stats().last_error, "checksum");
  EXPECT_EQ(s.stats().bad_in_row, 0);
}

TEST(OptoForceScanner, ResynchronisesAfterGarbage) {
  // Garbage holding a false header start (170, 7) and a lone 170.
  const Bytes garbage = {1, 2, 170, 7, 3, 170, 9, 9, 9};
  FrameScanner s(kDataHeader, kDataFrameBytes);
  const auto frames = scan(s, cat({garbage, kFrame, kFrame}));
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].counts[2], 1000);
  EXPECT_EQ(s.skipped_bytes(), static_cast<std::int64_t>(garbage.size()));
}

TEST(OptoForceScanner, ATruncatedFrameCostsOnlyItself) {
  const Bytes truncated(kFrame.begin(), kFrame.begin() + 9);
  FrameScanner s(kDataHeader, kDataFrameBytes);
  const auto frames = scan(s, cat({truncated, kFrame}));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].counts[1], -2);
  EXPECT_EQ(s.stats().bad, 1);  // the truncated one, read with the next frame's first bytes
}

TEST(OptoForceScanner, NoiseWithoutHeadersIsBadFramesToo) {
  FrameScanner s(kDataHeader, kDataFrameBytes);
  const auto frames = scan(s, Bytes(160, 0x55));
  EXPECT_TRUE(frames.empty());
  EXPECT_EQ(s.stats().bad, 10);  // every frame's length of garbage
  EXPECT_EQ(s.stats().bad_in_row, 10);
  EXPECT_STREQ(s.stats().last_error, "no header");
}

TEST(OptoForceScanner, FindsConfigFramesToo) {
  FrameScanner s(kConfigHeader, kConfigFrameBytes);
  const Bytes config = encode_config({Speed::hz333, Filter::hz15, false});
  int found = 0;
  for (std::uint8_t b : cat({Bytes{'t', 0}, config})) {
    if (s.push(b)) {
      ++found;
      const auto c = decode_config(s.frame());
      ASSERT_TRUE(c);
      EXPECT_EQ(c->speed, Speed::hz333);
    }
  }
  EXPECT_EQ(found, 1);
}

}  // namespace
}  // namespace testbed::protocols::optoforce
