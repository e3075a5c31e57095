// What a search's label and payload filters test (docs/storage.md, Filter columns), kept with
// each snapshot page as small integer codes, so that a filter over a million models scans a few
// bytes a model instead of comparing strings model by model. The codes are the page's own (a
// dictionary a page, its distinct labels and values sorted by text): a write builds the columns
// of the one page it copies, never a collection-wide dictionary, and pages stay immutable. The
// dictionaries' texts are copied into the columns, so that a filter reads a page's few
// contiguous arrays and never a model's payload (pointers to chase, a cache miss each).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "storage/model_payload.h"

namespace reebdex {

// A top-level scalar key of the page's payloads. Its values are the texts
// [values, values + value_count), sorted; a model that has the key has an entry: the place of its
// value among them, entries [codes, codes + entry_count) of PageFilterColumns::codes in slot
// order. A key every model of the page has (the usual payload schema) has an entry a slot; another
// names its models' slots in codes [slots, slots + entry_count).
struct PageFilterKey {
  std::uint32_t text = 0, values = 0, value_count = 0, codes = 0, entry_count = 0, slots = 0;
};

struct PageFilterColumns {
  // The page's distinct labels (sorted), then each key's text and its distinct values; text i is
  // texts[text_ends[i - 1], text_ends[i]), from 0 for the first.
  std::string texts;
  std::vector<std::uint32_t> text_ends;
  std::uint32_t label_count = 0;
  // A label code a model (its label's text), then the keys' entries and slots.
  std::vector<std::uint16_t> codes;
  std::vector<PageFilterKey> keys;  // sorted by text

  std::string_view text(std::uint32_t i) const {
    const std::uint32_t begin = i == 0 ? 0 : text_ends[i - 1];
    return std::string_view(texts).substr(begin, text_ends[i] - begin);
  }
};

// The columns of a page's models (at most 65,536: pages split at 512).
PageFilterColumns page_filter_columns(std::span<const std::string> labels,
                                      std::span<const SharedPayload> payloads);

// What a search keeps: a model with any of `labels` (any label when none) whose payload has every
// (key, value) of `filters` (ModelPayload::matches: the member's text equal to the value).
struct FilterTerms {
  std::span<const std::string> labels;
  std::span<const std::pair<std::string, std::string>> filters;
};

// Sets admitted[i] to 1 for each model i of the page the terms keep, 0 for the others
// (admitted has one entry a model of the page).
void admit_page_models(const PageFilterColumns& columns, const FilterTerms& terms,
                       std::span<std::uint8_t> admitted);

// Asks the processor for the columns' first bytes, so that a scan of many pages reads the next
// one while it tests this one.
void prefetch_filter_columns(const PageFilterColumns& columns);

}  // namespace reebdex
