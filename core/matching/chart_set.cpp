#include "core/matching/chart_set.h"

#include <algorithm>
#include <cmath>

namespace reebdex {

void compute_log_signature(ChartDescriptor& chart) {
  for (int k = 0; k < kSignatureSamples; ++k)
    chart.log_signature[k] = std::log(std::max(chart.signature[k], kLogSignatureFloor));
}

ChartSet chart_set(const ShapeSignature& shape) {
  ChartSet set;
  std::vector<ChartDescriptor> maximum_disks;
  for (const ReebChart& c : shape.charts) {
    ChartDescriptor d{c.id, float(c.area_ratio), float(c.f_span_ratio), c.signature, {}};
    compute_log_signature(d);
    if (c.type == ChartType::annulus) {
      set.annuli.push_back(d);
    } else if (shape.reeb_graph.nodes[c.lower_node].kind == CriticalKind::minimum) {
      set.disks.push_back(d);
    } else {
      maximum_disks.push_back(d);
    }
  }
  set.minimum_disks = set.disks.size();
  set.disks.insert(set.disks.end(), maximum_disks.begin(), maximum_disks.end());
  return set;
}

}  // namespace reebdex
