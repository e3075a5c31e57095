// A line plot as a self-contained SVG document (no scripts, no external fonts: the generic
// "sans-serif" family): the precision-recall curves of `reebdex eval --plot` and the stretching
// signatures of `reebdex signature --plot`.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace reebdex {

// Where the plot area lands, in SVG user units (y grows downwards): x_min is x = left, x_max is
// x = left + width; y_max is y = top, y_min is y = top + height.
struct LinePlotSvgLayout {
  static constexpr double left = 70, top = 60, width = 400, height = 380;
  static constexpr double legend_left = 500;  // legend to the right of the plot
  static constexpr double canvas_width = 760, canvas_height = 500;  // taller if the legend needs
};

struct PlotCurve {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (x, y)
  std::string colour;                             // "#rrggbb"; empty: the palette's next
};

struct LinePlot {
  std::string title, x_label, y_label;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  int ticks = 10;  // on each axis, with a grid line at each
  std::vector<PlotCurve> curves;
};

// One polyline per curve, in order, named in the legend; the title above. Names and labels are
// XML-escaped; points are clamped to the axes' ranges and non-finite ones dropped. The document
// starts with "<svg" and ends with "</svg>".
std::string line_plot_svg(const LinePlot& plot);

}  // namespace reebdex
