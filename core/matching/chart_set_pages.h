// The chart sets a ranking reads: runs of contiguous sets addressed by one position across them.
// A collection's snapshot is kept in pages so that a write copies one page, not the collection
// (docs/storage.md, Snapshot pages); a plain vector is one page.
#pragma once

#include <span>
#include <vector>

#include "core/matching/chart_set.h"

namespace reebdex {

class ChartSetPages {
 public:
  ChartSetPages(std::span<const ChartSet> all);    // NOLINT: one page, so a vector ranks as is
  ChartSetPages(const std::vector<ChartSet>& all)  // NOLINT
      : ChartSetPages(std::span<const ChartSet>(all)) {}
  explicit ChartSetPages(std::vector<std::span<const ChartSet>> pages);

  std::size_t size() const { return starts_.back(); }
  // The set at `position`, by a binary search over the pages' starts.
  const ChartSet& operator[](std::size_t position) const;

 private:
  std::vector<std::span<const ChartSet>> pages_;
  std::vector<std::size_t> starts_;  // pages_.size() + 1 entries, the last the total
};

}  // namespace reebdex
