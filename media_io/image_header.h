#pragma once
// An image file's width and height read from its header, before anything is decoded, so that a
// file claiming billions of pixels is refused in microseconds instead of being decoded for
// minutes (or aborting inside the decoder). Written by hand because OpenCV 4.6 has no public
// header-only call, and libpng's and libjpeg's each need a longjmp error handler for what are
// three fixed fields here. PNG (IHDR), JPEG (the first SOFn frame header) and BMP (the DIB
// header). Every length is checked against the bytes there are (fuzz/image_header_fuzzer.cc).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

namespace testbed::media_io {

struct ImageSize {
  std::uint32_t width_px = 0;
  std::uint32_t height_px = 0;
  double pixels() const { return static_cast<double>(width_px) * height_px; }
};

// The size from the first bytes of a PNG, JPEG or BMP file; nullopt when the bytes are none of
// those, are cut short before the size, or give a zero size.
std::optional<ImageSize> image_size_from_header(std::span<const std::uint8_t> head);

// How much of a file image_size() reads at most: a JPEG's frame header may follow metadata
// segments (EXIF, ICC profiles) of up to 64 KiB each.
inline constexpr std::size_t kImageHeaderReadBytes = 4u << 20;

// The same for a file (its first kImageHeaderReadBytes bytes).
std::optional<ImageSize> image_size(const std::filesystem::path& file);

}  // namespace testbed::media_io
