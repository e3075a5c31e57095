// A model's payload: the JSON object its user keeps with it (a title, a source URL, a licence),
// returned with the model and its search results, and filterable by equality on its top-level
// members (docs/storage.md, Payloads). Held in the snapshot parsed once, so that a filter costs a
// lookup a model, not a JSON parse.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

// The largest payload stored, as compact JSON text: a payload is metadata, not a document store.
constexpr std::size_t kMaxPayloadBytes = 16 * 1024;
// The deepest nesting of arrays and objects a payload may have: writing JSON back out recurses
// once a level (nlohmann::json::dump), and a few kilobytes of brackets would otherwise use up a
// thread's stack.
constexpr int kMaxPayloadDepth = 32;

struct ModelPayload {
  std::string json;  // a JSON object, compact (as nlohmann::json::dump() writes it)
  // Its top-level members whose values are not objects or arrays, by key: strings as their text,
  // numbers, true, false and null as JSON writes them. What filters compare with.
  std::vector<std::pair<std::string, std::string>> fields;

  // Whether the member `key` holds `value` (a string equal to it, or a scalar written so).
  bool matches(std::string_view key, std::string_view value) const;
};

using SharedPayload = std::shared_ptr<const ModelPayload>;  // null: the model has none

// "invalid_payload" for text that is not a JSON object, is over kMaxPayloadBytes once compact, or
// nests deeper than kMaxPayloadDepth.
// An empty object is no payload (null).
Result<SharedPayload> parse_payload(std::string_view text);

}  // namespace reebdex
