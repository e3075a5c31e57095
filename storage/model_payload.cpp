#include "storage/model_payload.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/base/json_nesting_depth.h"

namespace reebdex {

bool ModelPayload::matches(std::string_view key, std::string_view value) const {
  const auto at =
      std::lower_bound(fields.begin(), fields.end(), key,
                       [](const auto& field, std::string_view k) { return field.first < k; });
  return at != fields.end() && at->first == key && at->second == value;
}

Result<SharedPayload> parse_payload(std::string_view text) {
  // Spaces may make a payload's text longer than its compact form, not many times longer.
  if (text.size() > 4 * kMaxPayloadBytes)
    return make_error("invalid_payload",
                      "a payload may have at most " + std::to_string(kMaxPayloadBytes) + " bytes");
  if (json_nesting_depth(text) > kMaxPayloadDepth)
    return make_error("invalid_payload", "a payload may nest arrays and objects at most " +
                                             std::to_string(kMaxPayloadDepth) + " deep");
  const nlohmann::json parsed = nlohmann::json::parse(text, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_object())
    return make_error("invalid_payload", "a payload must be a JSON object");
  if (parsed.empty()) return SharedPayload();
  auto payload = std::make_shared<ModelPayload>();
  payload->json = parsed.dump();
  if (payload->json.size() > kMaxPayloadBytes)
    return make_error("invalid_payload",
                      "a payload may have at most " + std::to_string(kMaxPayloadBytes) +
                          " bytes, this has " + std::to_string(payload->json.size()));
  for (const auto& [key, value] : parsed.items()) {
    if (value.is_object() || value.is_array()) continue;
    payload->fields.emplace_back(key, value.is_string() ? value.get<std::string>() : value.dump());
  }
  // nlohmann::json's objects iterate in key order already; sorted again so matches() need not
  // rely on it.
  std::sort(payload->fields.begin(), payload->fields.end());
  return SharedPayload(std::move(payload));
}

}  // namespace reebdex
