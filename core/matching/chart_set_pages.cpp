#include "core/matching/chart_set_pages.h"

#include <algorithm>

namespace reebdex {

ChartSetPages::ChartSetPages(std::span<const ChartSet> all)
    : ChartSetPages(std::vector<std::span<const ChartSet>>{all}) {}

ChartSetPages::ChartSetPages(std::vector<std::span<const ChartSet>> pages)
    : pages_(std::move(pages)) {
  starts_.reserve(pages_.size() + 1);
  starts_.push_back(0);
  for (const auto& page : pages_) starts_.push_back(starts_.back() + page.size());
}

const ChartSet& ChartSetPages::operator[](std::size_t position) const {
  // The last page whose start is not above position: an empty page shares its start with the
  // next one, so it is never the last.
  const auto after = std::upper_bound(starts_.begin(), starts_.end() - 1, position);
  const std::size_t page = std::size_t(after - starts_.begin()) - 1;
  return pages_[page][position - starts_[page]];
}

}  // namespace reebdex
