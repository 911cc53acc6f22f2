#include "drawing/stroke_svg.h"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

namespace testbed::drawing {

std::string strokes_svg(const std::vector<PaperStroke>& strokes, const Eigen::Vector2d& sheet_m,
                        double pen_width_m) {
  const double w = sheet_m.x() * 1e3, h = sheet_m.y() * 1e3;
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.3f}mm\" height=\"{1:.3f}mm\" "
      "viewBox=\"0 0 {0:.3f} {1:.3f}\">\n"
      "<rect width=\"{0:.3f}\" height=\"{1:.3f}\" fill=\"white\" stroke=\"#ccc\" "
      "stroke-width=\"0.2\"/>\n"
      "<g fill=\"none\" stroke=\"#102a70\" stroke-width=\"{2:.3f}\" stroke-linecap=\"round\" "
      "stroke-linejoin=\"round\">\n",
      w, h, pen_width_m * 1e3);
  for (size_t i = 0; i < strokes.size(); ++i) {
    std::string d;
    for (size_t k = 0; k < strokes[i].size(); ++k) {
      const Eigen::Vector2d& p = strokes[i][k];
      d += fmt::format("{}{:.3f} {:.3f}", k == 0 ? "M" : " L", p.x() * 1e3 + w / 2,
                       h / 2 - p.y() * 1e3);
    }
    svg += fmt::format("<path id=\"stroke{}\" d=\"{}\"/>\n", i, d);
  }
  svg += "</g>\n</svg>\n";
  return svg;
}

void write_strokes_svg(const std::filesystem::path& file, const std::vector<PaperStroke>& strokes,
                       const Eigen::Vector2d& sheet_m, double pen_width_m) {
  std::ofstream out(file);
  out << strokes_svg(strokes, sheet_m, pen_width_m);
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace testbed::drawing
