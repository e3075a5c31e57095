#include "storage/stored_chart.h"

namespace reebdex {
namespace {

StoredChart stored_chart(const ShapeSignature& shape, const ReebChart& chart, int index) {
  StoredChart stored;
  stored.chart_index = index;
  stored.chart_id = chart.id;
  stored.type = chart.type;
  // The same test chart_set() makes to put a disk among the minima.
  stored.at_minimum = chart.type == ChartType::disk &&
                      shape.reeb_graph.nodes[chart.lower_node].kind == CriticalKind::minimum;
  stored.area_ratio = chart.area_ratio;
  stored.f_span_ratio = chart.f_span_ratio;
  const std::vector<double>& perimeters = chart.boundary_perimeters;
  if (perimeters.size() > 0) stored.perimeter_short = perimeters[0];
  if (perimeters.size() > 1) stored.perimeter_long = perimeters[1];
  stored.face_count = chart.face_count;
  stored.samples = chart.signature;
  return stored;
}

ChartDescriptor descriptor(const StoredChart& chart) {
  ChartDescriptor d{
      chart.chart_id, float(chart.area_ratio), float(chart.f_span_ratio), chart.samples, {}};
  compute_log_signature(d);
  return d;
}

}  // namespace

std::vector<StoredChart> stored_charts(const ShapeSignature& shape) {
  std::vector<StoredChart> charts;
  charts.reserve(shape.charts.size());
  for (std::size_t i = 0; i < shape.charts.size(); ++i)
    charts.push_back(stored_chart(shape, shape.charts[i], static_cast<int>(i)));
  return charts;
}

ChartSet chart_set_from_stored(std::span<const StoredChart> charts) {
  ChartSet set;
  std::vector<ChartDescriptor> maximum_disks;
  for (const StoredChart& chart : charts) {
    if (chart.type == ChartType::annulus) {
      set.annuli.push_back(descriptor(chart));
    } else if (chart.at_minimum) {
      set.disks.push_back(descriptor(chart));
    } else {
      maximum_disks.push_back(descriptor(chart));
    }
  }
  set.minimum_disks = set.disks.size();
  set.disks.insert(set.disks.end(), maximum_disks.begin(), maximum_disks.end());
  return set;
}

}  // namespace reebdex
