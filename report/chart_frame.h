#pragma once
// Pieces shared by the chart writers: finite data ranges and the legend call (PLplot's
// pllegend takes 28 arguments; this keeps that in one place).
#include <string>
#include <vector>

// PLplot's C++ stream, forward-declared so this header does not drag PLplot's include path
// into every user of the report library.
class plstream;

namespace testbed::report {

// U+2022 BULLET in UTF-8: a filled dot that the cairo and svg drivers draw as text.
inline constexpr const char* kDotGlyph = "\xe2\x80\xa2";

struct Range {
  double lo = 0;
  double hi = 0;
  bool empty = true;
  void add(double v);
  // Padded by `fraction` of its span; a zero span is widened so PLplot gets a valid window.
  Range padded(double fraction) const;
};

struct LegendEntry {
  std::string label;
  int colour = 1;
  enum class Kind { kLine, kSymbol, kBox } kind = Kind::kLine;
  int line_style = 1;  // PLplot lsty: 1 solid, 2 dashed
};

// Draws `entries` in rows of up to `columns` under the current viewport (outside it, so the
// legend never hides data).
void draw_legend_below(plstream& pls, const std::vector<LegendEntry>& entries, int columns,
                       double offset);

}  // namespace testbed::report
