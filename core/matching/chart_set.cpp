#include "core/matching/chart_set.h"

#include <algorithm>
#include <cmath>

#include "core/matching/spectral_distance.h"

namespace reebdex {

ChartDescriptor chart_descriptor(int chart_id, double area_ratio, double f_span_ratio,
                                 const Signature& signature, SampleScale scale) {
  Signature values = signature;
  if (scale == SampleScale::log)
    for (float& s : values) s = std::log(std::max(s, kLogSignatureFloor));
  ChartDescriptor d{
      chart_id, float(area_ratio), float(f_span_ratio), ChartSamples(values), {}, -1, -1, false};
  // The blocks of the values as kept (rounded): the bound holds for what the distance compares.
  const Signature kept = d.samples.values();
  constexpr int kPerBlock = kSignatureSamples / kSignatureBlocks;
  for (int b = 0; b < kSignatureBlocks; ++b) {
    float sum = 0;
    for (int k = 0; k < kPerBlock; ++k) sum += kept[std::size_t(b * kPerBlock + k)];
    d.blocks[b] = sum / kPerBlock;
  }
  return d;
}

bool charts_touch(const ChartDescriptor& a, const ChartDescriptor& b) {
  const auto shared = [](int node, const ChartDescriptor& c) {
    return node >= 0 && (node == c.lower_node || node == c.upper_node);
  };
  return shared(a.lower_node, b) || shared(a.upper_node, b);
}

ChartSet chart_set(std::span<const GroupedChart> charts) {
  ChartSet set;
  // Exactly as many as there are: a million resident sets would otherwise keep the spare
  // capacity of push_back's growth (three charts of 192 bytes for five annuli).
  const auto annuli =
      std::size_t(std::count_if(charts.begin(), charts.end(), [](const GroupedChart& c) {
        return c.group == ChartGroup::annulus;
      }));
  set.annuli.reserve(annuli);
  set.disks.reserve(charts.size() - annuli);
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

ChartSet placed_in(const ChartSet& set, std::pmr::memory_resource* resource) {
  ChartSet out{
      std::pmr::vector<ChartDescriptor>(set.disks, resource),
      std::pmr::vector<ChartDescriptor>(set.annuli, resource),
      set.minimum_disks,
      std::pmr::vector<float>(set.log_spectrum, resource),
      std::pmr::vector<float>(set.rigid, resource),
      std::pmr::vector<float>(set.d2, resource),
  };
  return out;
}

ChartGroup chart_group(const ShapeSignature& shape, const ReebChart& chart) {
  if (chart.type == ChartType::annulus) return ChartGroup::annulus;
  return shape.reeb_graph.nodes[chart.lower_node].kind == CriticalKind::minimum
             ? ChartGroup::minimum_disk
             : ChartGroup::maximum_disk;
}

ChartSet chart_set(const ShapeSignature& shape, SampleScale scale) {
  std::vector<GroupedChart> charts;
  charts.reserve(shape.charts.size());
  for (const ReebChart& c : shape.charts) {
    ChartDescriptor d = chart_descriptor(c.id, c.area_ratio, c.f_span_ratio, c.signature, scale);
    d.lower_node = c.lower_node;
    d.upper_node = c.upper_node;
    d.over_cut = c.over_cut;
    charts.push_back({chart_group(shape, c), d});
  }
  return chart_set(charts);
}

ChartSet chart_set(const ShapeSignature& shape, const std::vector<double>& eigenvalues,
                   SampleScale scale) {
  ChartSet set = chart_set(shape, scale);
  const std::vector<float> logs = log_spectrum(eigenvalues);
  set.log_spectrum.assign(logs.begin(), logs.end());
  return set;
}

}  // namespace reebdex
