// libFuzzer target: bytes from a serial port where an OptoForce DAQ should be (and a host's
// configuration bytes, for the virtual DAQ). The scanner must never crash or read past a frame;
// every frame it reports must carry the header and a checksum that matches, and must encode back
// to the same 16 bytes; every config frame that decodes must encode back to its bytes.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "protocols/optoforce/daq.h"

namespace optoforce = testbed::protocols::optoforce;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  optoforce::FrameScanner frames(optoforce::kDataHeader, optoforce::kDataFrameBytes);
  optoforce::FrameScanner configs(optoforce::kConfigHeader, optoforce::kConfigFrameBytes);
  for (size_t i = 0; i < size; ++i) {
    if (frames.push(data[i])) {
      const optoforce::ByteSpan f = frames.frame();
      if (f.size() != optoforce::kDataFrameBytes) std::abort();
      if (!std::equal(optoforce::kDataHeader.begin(), optoforce::kDataHeader.end(), f.begin())) {
        std::abort();
      }
      const optoforce::Bytes again = optoforce::encode_data(optoforce::decode_data(f));
      if (!std::equal(again.begin(), again.end(), f.begin(), f.end())) std::abort();
    }
    if (configs.push(data[i])) {
      const optoforce::ByteSpan f = configs.frame();
      if (const auto c = optoforce::decode_config(f)) {
        const optoforce::Bytes again = optoforce::encode_config(*c);
        if (!std::equal(again.begin(), again.end(), f.begin(), f.end())) std::abort();
      }
    }
  }
  if (frames.stats().bad < 0 || frames.skipped_bytes() > static_cast<std::int64_t>(size)) {
    std::abort();
  }
  // The whole input as one config frame, as the virtual DAQ decodes it.
  (void)optoforce::decode_config(optoforce::ByteSpan(data, size));
  return 0;
}
