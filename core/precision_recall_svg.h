// A precision-recall plot as a self-contained SVG document (no scripts, no external fonts: the
// generic "sans-serif" family), for comparing retrieval methods (DESIGN §4).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/retrieval_metrics.h"

namespace reebdex {

// Where the unit square of the plot lands, in SVG user units (y grows downwards): recall 0 is
// x = left, recall 1 is x = left + width; precision 1 is y = top, precision 0 is y = top + height.
struct PrecisionRecallSvgLayout {
  static constexpr double left = 70, top = 60, width = 400, height = 380;
  static constexpr double legend_left = 500;  // legend to the right of the plot
  static constexpr double canvas_width = 760, canvas_height = 500;  // taller if the legend needs
};

// One polyline per curve, in order, each in its own colour (10 fixed colours, then distinct hues),
// named in the legend; axes from 0 to 1 with ticks and a grid every 0.1, labelled "recall" (x) and
// "precision" (y); the title above. Names and title are XML-escaped; coordinates are clamped to
// [0, 1] and non-finite points dropped. The document starts with "<svg" and ends with "</svg>".
std::string precision_recall_svg(
    const std::vector<std::pair<std::string, std::vector<PrecisionRecallPoint>>>& curves,
    const std::string& title);

}  // namespace reebdex
