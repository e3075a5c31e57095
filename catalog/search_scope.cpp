#include "catalog/search_scope.h"

#include <algorithm>

namespace reebdex {

std::vector<std::uint8_t> admitted_models(const ModelPages& models, const SearchScope& scope) {
  if (!scope.filtered()) return {};
  std::vector<std::uint8_t> admitted(models.size(), 0);
  for (std::size_t i = 0; i < models.size(); ++i) {
    if (!scope.labels.empty() &&
        std::find(scope.labels.begin(), scope.labels.end(), models.label(i)) == scope.labels.end())
      continue;
    const SharedPayload& payload = models.payload(i);
    admitted[i] = std::all_of(scope.filters.begin(), scope.filters.end(), [&](const auto& f) {
      return payload && payload->matches(f.first, f.second);
    });
  }
  return admitted;
}

}  // namespace reebdex
