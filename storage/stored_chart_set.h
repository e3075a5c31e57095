// A stored model's ChartSet as ranking keeps it, the one way a load, a reindex and a write build
// it: chart_set_from_stored of its chart rows and eigenvalues, with_rigid_terms of its rigid
// terms, and, given a resource (a load's or a reindex's ChartArena), placed in it as it is built,
// so that the heap holds one set at a time rather than the collection.
#pragma once

#include <memory_resource>
#include <span>
#include <vector>

#include "core/matching/chart_set.h"
#include "storage/stored_chart.h"
#include "storage/stored_rigid_terms.h"

namespace reebdex {

ChartSet stored_chart_set(std::span<const StoredChart> charts,
                          const std::vector<double>& eigenvalues, const StoredRigidTerms& rigid,
                          SampleScale scale, std::pmr::memory_resource* placed = nullptr);

}  // namespace reebdex
