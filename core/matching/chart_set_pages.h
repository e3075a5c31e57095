// The chart sets a ranking reads: runs of contiguous sets addressed by one position across them,
// each run with the summary columns of its models (summary_columns.h) when its owner keeps them.
// A collection's snapshot is kept in pages so that a write copies one page, not the collection
// (docs/storage.md, Snapshot pages); a plain vector is one page, summarised by the ranking itself.
#pragma once

#include <span>
#include <vector>

#include "core/matching/chart_set.h"
#include "core/matching/summary_columns.h"

namespace reebdex {

struct ChartSetPage {
  std::span<const ChartSet> sets;
  const SummaryColumns* summary = nullptr;  // of `sets`, row for row; null: not kept
};

class ChartSetPages {
 public:
  ChartSetPages(std::span<const ChartSet> all);    // NOLINT: one page, so a vector ranks as is
  ChartSetPages(const std::vector<ChartSet>& all)  // NOLINT
      : ChartSetPages(std::span<const ChartSet>(all)) {}
  explicit ChartSetPages(std::vector<ChartSetPage> pages);

  std::size_t size() const { return starts_.back(); }
  // The set at `position`, by a binary search over the pages' starts.
  const ChartSet& operator[](std::size_t position) const;

  std::size_t page_count() const { return pages_.size(); }
  const ChartSetPage& page(std::size_t p) const { return pages_[p]; }
  std::size_t page_start(std::size_t p) const { return starts_[p]; }

 private:
  std::vector<ChartSetPage> pages_;
  std::vector<std::size_t> starts_;  // pages_.size() + 1 entries, the last the total
};

// Chart sets with their summaries, cut in pages as a snapshot cuts them: for rankings repeated
// over one collection outside the daemon (benchmarks, tests), which would otherwise summarise it
// at every query. The pivots are chosen from all of them, as a snapshot's load chooses them.
class SummarisedChartSets {
 public:
  explicit SummarisedChartSets(std::vector<ChartSet> sets, std::size_t page_size = 256);
  const std::vector<ChartSet>& sets() const { return sets_; }
  ChartSetPages pages() const;

 private:
  std::vector<ChartSet> sets_;
  std::size_t page_size_;
  std::vector<SummaryColumns> summaries_;
};

}  // namespace reebdex
