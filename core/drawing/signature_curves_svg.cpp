#include "core/drawing/signature_curves_svg.h"

#include <algorithm>
#include <cmath>

#include "core/drawing/chart_colour.h"
#include "core/drawing/line_plot_svg.h"

namespace reebdex {
namespace {

// 1, 2 or 5 times a power of ten, at least `v` (and at least 1: λ of a canonical chart is 1).
double round_ceiling(double v) {
  if (!(v > 1)) return 1;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double step : {1.0, 2.0, 5.0, 10.0})
    if (step * decade >= v) return step * decade;
  return 10 * decade;
}

}  // namespace

std::string signature_curves_svg(const ShapeSignature& signature, const std::vector<int>& chart_ids,
                                 const std::string& title) {
  LinePlot plot;
  plot.title = title;
  plot.x_label = "ρ";
  plot.y_label = "λ(ρ)";
  double highest = 0;
  for (const ReebChart& chart : signature.charts) {
    if (!chart_ids.empty() &&
        std::find(chart_ids.begin(), chart_ids.end(), chart.id) == chart_ids.end())
      continue;
    PlotCurve curve{"chart " + std::to_string(chart.id) + " (" + chart_type_name(chart.type) + ")",
                    {},
                    hex_colour(chart_colour(chart.id), 0.8)};
    for (int k = 0; k < kSignatureSamples; ++k) {
      const double lambda = chart.signature[std::size_t(k)];
      curve.points.emplace_back(double(k + 1) / kSignatureSamples, lambda);
      if (std::isfinite(lambda)) highest = std::max(highest, lambda);
    }
    plot.curves.push_back(std::move(curve));
  }
  plot.y_max = round_ceiling(highest);
  return line_plot_svg(plot);
}

}  // namespace reebdex
