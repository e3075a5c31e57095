#include "core/drawing/precision_recall_svg.h"

namespace reebdex {

std::string precision_recall_svg(
    const std::vector<std::pair<std::string, std::vector<PrecisionRecallPoint>>>& curves,
    const std::string& title) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = "recall";
  plot.y_label = "precision";
  for (const auto& [name, points] : curves) {
    PlotCurve curve{name, {}, ""};
    for (const PrecisionRecallPoint& p : points) curve.points.emplace_back(p.recall, p.precision);
    plot.curves.push_back(std::move(curve));
  }
  return line_plot_svg(plot);
}

}  // namespace reebdex
