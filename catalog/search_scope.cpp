#include "catalog/search_scope.h"

namespace reebdex {

std::vector<std::uint8_t> admitted_models(const ModelPages& models, const SearchScope& scope) {
  if (!scope.filtered()) return {};
  std::vector<std::uint8_t> admitted(models.size(), 0);
  const FilterTerms terms{scope.labels, scope.filters};
  const auto pages = models.pages();
  std::size_t start = 0;
  for (std::size_t p = 0; p < pages.size(); ++p) {
    // The scan waits on memory, not on its comparisons: the next page is fetched meanwhile.
    if (p + 1 < pages.size()) prefetch_filter_columns(pages[p + 1]->filters);
    const std::size_t size = pages[p]->ids.size();
    admit_page_models(pages[p]->filters, terms, std::span(admitted).subspan(start, size));
    start += size;
  }
  return admitted;
}

}  // namespace reebdex
