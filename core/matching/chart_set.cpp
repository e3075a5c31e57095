#include "core/matching/chart_set.h"

#include <algorithm>
#include <cmath>

#include "core/matching/spectral_distance.h"

namespace reebdex {

void compute_log_signature(ChartDescriptor& chart) {
  for (int k = 0; k < kSignatureSamples; ++k)
    chart.log_signature[k] = std::log(std::max(chart.signature[k], kLogSignatureFloor));
  constexpr int kPerBlock = kSignatureSamples / kSignatureBlocks;
  for (int b = 0; b < kSignatureBlocks; ++b) {
    float sum = 0;
    for (int k = 0; k < kPerBlock; ++k) sum += chart.log_signature[b * kPerBlock + k];
    chart.log_blocks[b] = sum / kPerBlock;
  }
}

ChartDescriptor chart_descriptor(int chart_id, double area_ratio, double f_span_ratio,
                                 const Signature& signature) {
  ChartDescriptor d{chart_id, float(area_ratio), float(f_span_ratio), signature, {}, {}};
  compute_log_signature(d);
  return d;
}

ChartSet chart_set(std::span<const GroupedChart> charts) {
  ChartSet set;
  std::vector<ChartDescriptor> maximum_disks;
  for (const GroupedChart& c : charts) {
    if (c.group == ChartGroup::annulus)
      set.annuli.push_back(c.descriptor);
    else if (c.group == ChartGroup::minimum_disk)
      set.disks.push_back(c.descriptor);
    else
      maximum_disks.push_back(c.descriptor);
  }
  set.minimum_disks = set.disks.size();
  set.disks.insert(set.disks.end(), maximum_disks.begin(), maximum_disks.end());
  return set;
}

ChartGroup chart_group(const ShapeSignature& shape, const ReebChart& chart) {
  if (chart.type == ChartType::annulus) return ChartGroup::annulus;
  return shape.reeb_graph.nodes[chart.lower_node].kind == CriticalKind::minimum
             ? ChartGroup::minimum_disk
             : ChartGroup::maximum_disk;
}

ChartSet chart_set(const ShapeSignature& shape) {
  std::vector<GroupedChart> charts;
  charts.reserve(shape.charts.size());
  for (const ReebChart& c : shape.charts)
    charts.push_back(
        {chart_group(shape, c), chart_descriptor(c.id, c.area_ratio, c.f_span_ratio, c.signature)});
  return chart_set(charts);
}

ChartSet chart_set(const ShapeSignature& shape, const std::vector<double>& eigenvalues) {
  ChartSet set = chart_set(shape);
  set.log_spectrum = log_spectrum(eigenvalues);
  return set;
}

}  // namespace reebdex
