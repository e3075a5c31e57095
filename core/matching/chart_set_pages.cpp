#include "core/matching/chart_set_pages.h"

#include <algorithm>

#include "core/base/parallel_for.h"

namespace reebdex {

ChartSetPages::ChartSetPages(std::span<const ChartSet> all)
    : ChartSetPages(std::vector<ChartSetPage>{{all, nullptr}}) {}

ChartSetPages::ChartSetPages(std::vector<ChartSetPage> pages) : pages_(std::move(pages)) {
  starts_.reserve(pages_.size() + 1);
  starts_.push_back(0);
  for (const auto& page : pages_) starts_.push_back(starts_.back() + page.sets.size());
}

const ChartSet& ChartSetPages::operator[](std::size_t position) const {
  // The last page whose start is not above position: an empty page shares its start with the
  // next one, so it is never the last.
  const auto after = std::upper_bound(starts_.begin(), starts_.end() - 1, position);
  const std::size_t page = std::size_t(after - starts_.begin()) - 1;
  return pages_[page].sets[position - starts_[page]];
}

SummarisedChartSets::SummarisedChartSets(std::vector<ChartSet> sets, std::size_t page_size)
    : sets_(std::move(sets)), page_size_(std::max<std::size_t>(page_size, 1)) {
  const auto pivots = RigidPivots::chosen_from(sets_);
  const std::size_t pages = (sets_.size() + page_size_ - 1) / page_size_;
  summaries_.resize(pages);
  parallel_for(pages, 0, [&](std::size_t p) {
    const std::size_t start = p * page_size_;
    summaries_[p] = SummaryColumns(
        std::span<const ChartSet>(sets_).subspan(start, std::min(page_size_, sets_.size() - start)),
        pivots);
  });
}

ChartSetPages SummarisedChartSets::pages() const {
  std::vector<ChartSetPage> pages;
  for (std::size_t p = 0; p < summaries_.size(); ++p)
    pages.push_back({std::span<const ChartSet>(sets_).subspan(p * page_size_, summaries_[p].size()),
                     &summaries_[p]});
  return ChartSetPages(std::move(pages));
}

}  // namespace reebdex
