#include "storage/stored_chart_set.h"

namespace reebdex {

ChartSet stored_chart_set(std::span<const StoredChart> charts,
                          const std::vector<double>& eigenvalues, const StoredRigidTerms& rigid,
                          SampleScale scale, std::pmr::memory_resource* placed) {
  ChartSet set = with_rigid_terms(chart_set_from_stored(charts, eigenvalues, scale), rigid);
  if (placed) return placed_in(set, placed);
  return set;
}

}  // namespace reebdex
