#include "report/plot_canvas.h"

#include <plplot/plstream.h>

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "media_io/image_file.h"

namespace testbed::report {
namespace {

bool has_device(const std::string& name) {
  // plgDevs fills caller-owned arrays; `count` goes in as their capacity.
  const char* menu_array[128] = {};
  const char* name_array[128] = {};
  const char** menu = menu_array;
  const char** names = name_array;
  int count = 128;
  plgDevs(&menu, &names, &count);
  for (int i = 0; i < count; ++i) {
    if (names[i] && name == names[i]) return true;
  }
  return false;
}

// Matplotlib's "tab10" after white/black, then a light grey for grid lines.
constexpr int kPalette[][3] = {{255, 255, 255}, {0, 0, 0},       {31, 119, 180},  {255, 127, 14},
                               {44, 160, 44},   {214, 39, 40},   {148, 103, 189}, {140, 86, 75},
                               {227, 119, 194}, {127, 127, 127}, {188, 189, 34},  {23, 190, 207},
                               {220, 220, 220}};
constexpr int kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

}  // namespace

const std::vector<PlotDevice>& available_plot_devices() {
  static const std::vector<PlotDevice> devices = [] {
    std::vector<PlotDevice> out;
    // memcairo draws exactly what pngcairo draws, into our buffer; OpenCV then encodes the PNG
    // with its defaults (zlib level 1, RLE, one fixed row filter): 9 ms for a 1000 x 620 plot,
    // a third of an explicit IMWRITE_PNG_COMPRESSION 1 (libpng's adaptive filters) and far less
    // than cairo's own PNG writer, which cost more than the whole simulation of a 27 s drawing
    // run (callgrind). The files are about 2.5x larger (~140 kB).
    if (has_device("memcairo")) {
      out.push_back({PlotFormat::kPng, "memcairo", ".png"});
    } else if (has_device("pngcairo")) {
      out.push_back({PlotFormat::kPng, "pngcairo", ".png"});
    } else if (has_device("mem")) {
      out.push_back({PlotFormat::kPng, "mem", ".png"});
    }
    if (has_device("svgcairo")) {
      out.push_back({PlotFormat::kSvg, "svgcairo", ".svg"});
    } else if (has_device("svg")) {
      out.push_back({PlotFormat::kSvg, "svg", ".svg"});
    }
    return out;
  }();
  return devices;
}

int series_colour(size_t i) { return 2 + static_cast<int>(i % 10); }

PlotCanvas::PlotCanvas(const PlotDevice& device, std::filesystem::path file, int width, int height)
    : file_(std::move(file)), width_(width), height_(height), pls_(std::make_unique<plstream>()) {
  std::error_code ec;
  std::filesystem::remove(file_, ec);  // so finish() can tell a fresh file from a stale one
  int r[kPaletteSize], g[kPaletteSize], b[kPaletteSize];
  for (int i = 0; i < kPaletteSize; ++i) {
    r[i] = kPalette[i][0];
    g[i] = kPalette[i][1];
    b[i] = kPalette[i][2];
  }
  pls_->scmap0(r, g, b, kPaletteSize);
  crude_ = device.driver == "mem";
  if (device.driver == "mem" || device.driver == "memcairo") {
    // No spage here: the mem driver takes its size from smem, and a page size on top makes it
    // draw outside the buffer.
    mem_.assign(static_cast<size_t>(width) * height * 3, 255);  // white page
    pls_->smem(width, height, mem_.data());
  } else {
    pls_->spage(0, 0, width, height, 0, 0);
    pls_->sfnam(file_.string().c_str());
  }
  pls_->sdev(device.driver.c_str());
  pls_->init();
  pls_->adv(0);
}

PlotCanvas::~PlotCanvas() {
  try {
    finish();
  } catch (...) {
    // The destructor runs during unwinding too; the caller already has an error then.
  }
}

void PlotCanvas::finish() {
  if (finished_) return;
  finished_ = true;
  pls_.reset();  // plend1(): flushes and closes the driver's file
  if (!mem_.empty()) {
    const cv::Mat rgb(height_, width_, CV_8UC3, mem_.data());
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    if (!media_io::write_image(file_, bgr)) {
      throw std::runtime_error(fmt::format("{}: cannot write PNG", file_.string()));
    }
  }
  std::error_code ec;
  if (!std::filesystem::exists(file_, ec) || std::filesystem::file_size(file_, ec) == 0) {
    throw std::runtime_error(fmt::format("{}: plot driver wrote nothing", file_.string()));
  }
}

}  // namespace testbed::report
