#include "catalog/search_scope.h"

namespace reebdex {

std::vector<std::uint8_t> admitted_models(const ModelPages& models, const SearchScope& scope) {
  if (!scope.filtered()) return {};
  std::vector<std::uint8_t> admitted(models.size(), 0);
  const FilterTerms terms{scope.labels, scope.filters};
  std::size_t start = 0;
  for (const auto& page : models.pages()) {
    admit_page_models(page->filters, page->labels, page->payloads, terms,
                      std::span(admitted).subspan(start, page->ids.size()));
    start += page->ids.size();
  }
  return admitted;
}

}  // namespace reebdex
