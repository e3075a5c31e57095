// A precision-recall plot as a self-contained SVG document (no scripts, no external fonts: the
// generic "sans-serif" family), for comparing retrieval methods (docs/matching.md, Retrieval
// metrics).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/drawing/line_plot_svg.h"
#include "core/evaluation/retrieval_metrics.h"

namespace reebdex {

// The layout is line_plot_svg's, with recall on x and precision on y, both from 0 to 1.
using PrecisionRecallSvgLayout = LinePlotSvgLayout;

// One polyline per curve, in order, each in its own colour (10 fixed colours, then distinct hues),
// named in the legend; axes from 0 to 1 with ticks and a grid every 0.1, labelled "recall" (x) and
// "precision" (y); the title above. Names and title are XML-escaped; coordinates are clamped to
// [0, 1] and non-finite points dropped. The document starts with "<svg" and ends with "</svg>".
std::string precision_recall_svg(
    const std::vector<std::pair<std::string, std::vector<PrecisionRecallPoint>>>& curves,
    const std::string& title);

}  // namespace reebdex
