// Which models a search ranks and which part of its ranking it answers with, as search engines
// page and filter: `offset` and `k` page through the ranking, labels and payload filters narrow
// the models ranked before the top k is taken, so that a filtered answer is exact (the k nearest
// of the models admitted), not the filtered part of an unfiltered top k.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/matching/match_mode.h"
#include "storage/model_index.h"

namespace reebdex {

struct SearchScope {
  SearchScope(int k = 10) : k(k) {}  // NOLINT: a plain k is the common scope
  int k = 10;
  int offset = 0;                   // ranked answers skipped before the k returned
  std::vector<std::string> labels;  // a model is admitted with any of them; none: every label
  // A model is admitted when its payload has every (key, value) (ModelPayload::matches), as
  // its page's filter columns tell (storage/page_filter_columns.h).
  std::vector<std::pair<std::string, std::string>> filters;
  // What the ranking measures (core/matching/match_mode.h): partial ranks by how well each model
  // contains the query, and analyses an uploaded query as a part (part_analysis_options).
  MatchMode mode = MatchMode::global;

  bool filtered() const { return !labels.empty() || !filters.empty(); }
};

// One entry a model of `models`, non-zero for those the scope admits; empty when it admits all.
std::vector<std::uint8_t> admitted_models(const ModelPages& models, const SearchScope& scope);

}  // namespace reebdex
