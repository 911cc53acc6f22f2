#include "media_io/png_file.h"

#include <png.h>
#include <zlib.h>

#include <fmt/format.h>
#include <unistd.h>

#include <csetjmp>
#include <cstdio>
#include <system_error>
#include <vector>

namespace testbed::media_io {
namespace {

// libpng reports errors by longjmp: everything live across the setjmp below is plain data,
// owned by the caller, so the jump skips no destructor.
bool encode(std::FILE* out, const cv::Mat& image, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, out);
  const int channels = image.channels();
  const int color_type = channels == 1   ? PNG_COLOR_TYPE_GRAY
                         : channels == 3 ? PNG_COLOR_TYPE_RGB
                                         : PNG_COLOR_TYPE_RGB_ALPHA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), 8, color_type, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(png, Z_BEST_SPEED);
  png_set_compression_strategy(png, Z_RLE);
  png_write_info(png, info);
  if (channels >= 3) png_set_bgr(png);  // OpenCV's channel order
  png_write_image(png, rows);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

bool png_writable(const cv::Mat& image) {
  const int channels = image.channels();
  return !image.empty() && image.depth() == CV_8U && image.dims == 2 &&
         (channels == 1 || channels == 3 || channels == 4);
}

bool write_png_file(const std::filesystem::path& file, const cv::Mat& image) {
  if (!png_writable(image)) return false;
  std::vector<png_bytep> rows(static_cast<size_t>(image.rows));
  // libpng takes non-const rows but only reads them when writing.
  for (int r = 0; r < image.rows; ++r) {
    rows[static_cast<size_t>(r)] = const_cast<png_bytep>(image.ptr<png_byte>(r));
  }
  // A file is written beside its name and renamed into place, so a reader (the console, a
  // report) never sees half a PNG and a failed write leaves nothing. Something that exists and
  // is not a regular file (a FIFO, a device) is written in place and never removed.
  std::error_code ec;
  const bool in_place =
      std::filesystem::exists(file, ec) && !std::filesystem::is_regular_file(file, ec);
  std::filesystem::path target = file;
  if (!in_place) target += fmt::format(".tmp{}", static_cast<long>(getpid()));
  std::FILE* out = std::fopen(target.c_str(), "wb");
  if (out == nullptr) return false;
  const bool encoded = encode(out, image, rows.data());
  const bool closed = std::fclose(out) == 0;
  if (in_place) return encoded && closed;
  if (encoded && closed) {
    std::filesystem::rename(target, file, ec);
    if (!ec) return true;
  }
  std::filesystem::remove(target, ec);
  return false;
}

}  // namespace testbed::media_io
