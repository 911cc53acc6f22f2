#pragma once
// One PLplot output file: picks the driver, sets the report's palette and page size, and
// finishes the file when done. Drivers are looked up in the installed PLplot before use,
// because plinit() on an unknown device falls back to asking on stdin, which would hang a
// headless run.
//
// PNG comes from "memcairo" or "pngcairo" (Debian package plplot-driver-cairo), else from
// PLplot's built-in "mem" raster driver encoded with OpenCV (cruder lines and Hershey text, but no
// extra package). SVG comes from "svgcairo", else from the built-in "svg" driver.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

// PLplot's C++ stream, forward-declared so this header does not drag PLplot's include path
// into every user of the report library.
class plstream;

namespace testbed::report {

enum class PlotFormat { kPng, kSvg };

struct PlotDevice {
  PlotFormat format;
  std::string driver;     // PLplot device name, e.g. "pngcairo"
  std::string extension;  // ".png" or ".svg"
};

// The best available driver per format (at most one PNG and one SVG), probed once.
const std::vector<PlotDevice>& available_plot_devices();

// Colour indices in the report's cmap0 palette.
inline constexpr int kBackground = 0;
inline constexpr int kForeground = 1;
inline constexpr int kGrid = 12;
// A distinct colour for series i (cycles after ten).
int series_colour(size_t i);

class PlotCanvas {
 public:
  // Opens `file` on `device`, a page of width x height pixels (SVG: user units).
  PlotCanvas(const PlotDevice& device, std::filesystem::path file, int width, int height);
  ~PlotCanvas();
  PlotCanvas(const PlotCanvas&) = delete;
  PlotCanvas& operator=(const PlotCanvas&) = delete;

  // The page is already begun (adv(0)): draw with vpor/wind/box, not env(), which begins
  // another page (the mem driver crashes on that).
  plstream& pls() { return *pls_; }
  // True for raster output without anti-aliased fonts (mem driver): callers thin out text.
  bool crude() const { return crude_; }
  // Ends the page and writes the file; throws std::runtime_error naming it if nothing was
  // written. Called by the destructor too (errors swallowed there).
  void finish();

 private:
  std::filesystem::path file_;
  int width_;
  int height_;
  std::vector<unsigned char> mem_;  // RGB buffer for the "mem" and "memcairo" drivers
  bool crude_ = false;              // the "mem" driver
  std::unique_ptr<plstream> pls_;
  bool finished_ = false;
};

}  // namespace testbed::report
