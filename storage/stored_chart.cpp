#include "storage/stored_chart.h"

#include "core/matching/spectral_distance.h"

namespace reebdex {
namespace {

StoredChart stored_chart(const ShapeSignature& shape, const ReebChart& chart, int index) {
  StoredChart stored;
  stored.chart_index = index;
  stored.chart_id = chart.id;
  stored.type = chart.type;
  stored.at_minimum = chart_group(shape, chart) == ChartGroup::minimum_disk;
  stored.area_ratio = chart.area_ratio;
  stored.f_span_ratio = chart.f_span_ratio;
  const std::vector<double>& perimeters = chart.boundary_perimeters;
  if (perimeters.size() > 0) stored.perimeter_short = perimeters[0];
  if (perimeters.size() > 1) stored.perimeter_long = perimeters[1];
  stored.face_count = chart.face_count;
  stored.samples = chart.signature;
  stored.lower_node = chart.lower_node;
  stored.upper_node = chart.upper_node;
  return stored;
}

}  // namespace

std::vector<StoredChart> stored_charts(const ShapeSignature& shape) {
  std::vector<StoredChart> charts;
  charts.reserve(shape.charts.size());
  for (std::size_t i = 0; i < shape.charts.size(); ++i)
    charts.push_back(stored_chart(shape, shape.charts[i], static_cast<int>(i)));
  return charts;
}

ChartSet chart_set_from_stored(std::span<const StoredChart> charts,
                               const std::vector<double>& eigenvalues, SampleScale scale) {
  std::vector<GroupedChart> grouped;
  grouped.reserve(charts.size());
  for (const StoredChart& c : charts) {
    const ChartGroup group = c.type == ChartType::annulus ? ChartGroup::annulus
                             : c.at_minimum               ? ChartGroup::minimum_disk
                                                          : ChartGroup::maximum_disk;
    ChartDescriptor d =
        chart_descriptor(c.chart_id, c.area_ratio, c.f_span_ratio, c.samples, scale);
    d.lower_node = c.lower_node.value_or(-1);
    d.upper_node = c.upper_node.value_or(-1);
    grouped.push_back({group, d});
  }
  ChartSet set = chart_set(grouped);
  const std::vector<float> logs = log_spectrum(eigenvalues);
  set.log_spectrum.assign(logs.begin(), logs.end());
  return set;
}

}  // namespace reebdex
