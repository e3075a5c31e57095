// What a search's label and payload filters test (docs/storage.md, Filter columns), kept with
// each snapshot page as small integer codes, so that a filter over a million models scans a few
// bytes a model instead of comparing strings model by model. The codes are the page's own (a
// dictionary a page, its distinct labels and values sorted by text): a write builds the columns
// of the one page it copies, never a collection-wide dictionary, and pages stay immutable.
// The dictionaries name their texts by where they are in the page (a model's slot, a field of
// its payload), so the columns copy no string.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "storage/model_payload.h"

namespace reebdex {

// A text of the page: models' labels[slot], or payloads[slot]->fields[field].first (a key) or
// .second (a value).
struct PageText {
  std::uint16_t slot = 0, field = 0;
};

struct PageFilterColumns {
  // One a model: its label's place in label_texts, which holds the page's distinct labels
  // (the slot of a model having each), sorted by text.
  std::vector<std::uint16_t> label_codes;
  std::vector<std::uint16_t> label_texts;
  // The distinct top-level scalar keys of the page's payloads, sorted by text. Key k's entries,
  // one a model that has it in slot order, are entry_codes[key_entries[k], key_entries[k + 1]):
  // each the place of the model's value among the key's distinct values, which are
  // value_texts[key_values[k], key_values[k + 1]) sorted by text. A key that every model of the
  // page has (the usual payload schema) has an entry a slot; another names its models'
  // slots in entry_slots[key_slots[k], key_slots[k + 1]).
  std::vector<PageText> key_texts;
  std::vector<std::uint32_t> key_entries, key_slots, key_values;  // key_texts.size() + 1 each
  std::vector<std::uint16_t> entry_codes, entry_slots;
  std::vector<PageText> value_texts;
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
void admit_page_models(const PageFilterColumns& columns, std::span<const std::string> labels,
                       std::span<const SharedPayload> payloads, const FilterTerms& terms,
                       std::span<std::uint8_t> admitted);

}  // namespace reebdex
