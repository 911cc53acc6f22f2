#include "report/chart_frame.h"

#include <plplot/plstream.h>

#include <algorithm>
#include <cmath>

#include "report/text_escape.h"

namespace testbed::report {

void Range::add(double v) {
  if (!std::isfinite(v)) return;
  if (empty) {
    lo = hi = v;
    empty = false;
  } else {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
}

Range Range::padded(double fraction) const {
  Range r = *this;
  double span = hi - lo;
  if (span <= 0) span = std::max(std::fabs(hi) * 0.1, 1e-9);
  r.lo = lo - span * fraction;
  r.hi = hi + span * fraction;
  if (hi == lo) {
    r.lo = lo - span;
    r.hi = hi + span;
  }
  return r;
}

void draw_legend_below(plstream& pls, const std::vector<LegendEntry>& entries, int columns,
                       double offset) {
  if (entries.empty()) return;
  const PLINT n = static_cast<PLINT>(entries.size());
  const PLINT ncol = std::max(1, std::min(columns, static_cast<int>(n)));
  const PLINT nrow = (n + ncol - 1) / ncol;
  std::vector<PLINT> opt(n), colours(n), styles(n, 1), box_patterns(n, 0), symbol_numbers(n, 1);
  std::vector<PLFLT> widths(n, 2.0), scales(n, 1.0), box_scales(n, 0.8);
  std::vector<std::string> labels(n);
  std::vector<const char*> texts(n), symbols(n, kDotGlyph);
  for (PLINT i = 0; i < n; ++i) {
    const LegendEntry& e = entries[i];
    opt[i] = e.kind == LegendEntry::Kind::kLine     ? PL_LEGEND_LINE
             : e.kind == LegendEntry::Kind::kSymbol ? PL_LEGEND_SYMBOL
                                                    : PL_LEGEND_COLOR_BOX;
    colours[i] = e.colour;
    styles[i] = e.line_style;
    labels[i] = plplot_escape(e.label);
    texts[i] = labels[i].c_str();
  }
  std::vector<PLINT> text_colours(n, 1);
  PLFLT legend_width = 0;
  PLFLT legend_height = 0;
  pls.col0(1);
  pls.legend(&legend_width, &legend_height, PL_LEGEND_BACKGROUND,
             PL_POSITION_BOTTOM | PL_POSITION_OUTSIDE, 0.0, offset, 0.06, 0, 1, 1, nrow, ncol, n,
             opt.data(), 0.8, 0.8, 1.8, 0.0, text_colours.data(), texts.data(), colours.data(),
             box_patterns.data(), box_scales.data(), widths.data(), colours.data(), styles.data(),
             widths.data(), colours.data(), scales.data(), symbol_numbers.data(), symbols.data());
}

}  // namespace testbed::report
