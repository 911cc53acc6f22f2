#include "media_io/image_header.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <vector>

namespace testbed::media_io {
namespace {

std::uint32_t be16(const std::uint8_t* p) { return (std::uint32_t{p[0]} << 8) | p[1]; }
std::uint32_t be32(const std::uint8_t* p) { return (be16(p) << 16) | be16(p + 2); }
std::uint32_t le16(const std::uint8_t* p) { return (std::uint32_t{p[1]} << 8) | p[0]; }
std::uint32_t le32(const std::uint8_t* p) { return (le16(p + 2) << 16) | le16(p); }

std::optional<ImageSize> nonzero(std::uint32_t width_px, std::uint32_t height_px) {
  if (width_px == 0 || height_px == 0) return std::nullopt;
  return ImageSize{width_px, height_px};
}

// The signature, then the IHDR chunk, which the PNG specification requires to come first.
std::optional<ImageSize> png_size(std::span<const std::uint8_t> b) {
  constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24 || !std::equal(kSignature.begin(), kSignature.end(), b.begin())) {
    return std::nullopt;
  }
  if (std::memcmp(b.data() + 12, "IHDR", 4) != 0) return std::nullopt;
  return nonzero(be32(b.data() + 16), be32(b.data() + 20));
}

// Markers from SOI until the first start-of-frame (SOF0..SOF15 less DHT C4, JPG C8, DAC CC),
// whose header is length(2) precision(1) height(2) width(2). Every other segment is skipped by
// its length, stray bytes between segments one by one (as libjpeg does); a scan (SOS) before
// any frame header means there is no size to read.
std::optional<ImageSize> jpeg_size(std::span<const std::uint8_t> b) {
  if (b.size() < 4 || b[0] != 0xff || b[1] != 0xd8) return std::nullopt;
  std::size_t i = 2;
  while (i + 1 < b.size()) {
    if (b[i] != 0xff) {  // stray bytes between segments: libjpeg skips them with a warning
      ++i;
      continue;
    }
    const std::uint8_t marker = b[i + 1];
    if (marker == 0xff) {  // fill byte before a marker
      ++i;
      continue;
    }
    i += 2;
    // Markers without a segment: TEM and the restart markers.
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) continue;
    if (marker == 0xd9 || marker == 0xda) return std::nullopt;  // EOI or SOS before a frame
    if (i + 2 > b.size()) return std::nullopt;
    const std::size_t length = be16(b.data() + i);
    if (length < 2) return std::nullopt;
    const bool frame =
        marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
    if (frame) {
      if (length < 7 || i + 7 > b.size()) return std::nullopt;
      return nonzero(be16(b.data() + i + 5), be16(b.data() + i + 3));
    }
    i += length;
  }
  return std::nullopt;
}

// "BM", then the DIB header's size at 14: 12 for the OS/2 core header (16-bit width and
// height), 40 or more for the Windows ones (32-bit, the height negative for top-down rows).
std::optional<ImageSize> bmp_size(std::span<const std::uint8_t> b) {
  if (b.size() < 26 || b[0] != 'B' || b[1] != 'M') return std::nullopt;
  const std::uint32_t dib_bytes = le32(b.data() + 14);
  if (dib_bytes == 12) return nonzero(le16(b.data() + 18), le16(b.data() + 20));
  if (dib_bytes < 40) return std::nullopt;
  const auto width = static_cast<std::int32_t>(le32(b.data() + 18));
  const auto height = static_cast<std::int32_t>(le32(b.data() + 22));
  if (width <= 0 || height == INT32_MIN) return std::nullopt;
  return nonzero(static_cast<std::uint32_t>(width),
                 static_cast<std::uint32_t>(height < 0 ? -height : height));
}

}  // namespace

std::optional<ImageSize> image_size_from_header(std::span<const std::uint8_t> head) {
  if (auto s = png_size(head)) return s;
  if (auto s = jpeg_size(head)) return s;
  return bmp_size(head);
}

std::optional<ImageSize> image_size(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::vector<std::uint8_t> head(kImageHeaderReadBytes);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return image_size_from_header(head);
}

}  // namespace testbed::media_io
