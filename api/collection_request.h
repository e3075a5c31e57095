// The JSON bodies of POST /v1/collections, {"name": "...", "settings": {...}}, of
// PATCH /v1/collections/{c}, {"settings": {...}}, of PUT /v1/aliases/{a} and of
// PATCH /v1/collections/{c}/models/{id}, {"payload": {...}}, parsed into what the routes need.
// Other members are ignored. Never throws, whatever the bytes. Each is parsed by parse_json_body
// (api/json_body.h): "body_too_large" over 1 MiB, "invalid_json" nested deeper than 64.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/pipeline/collection_settings.h"
#include "storage/model_payload.h"

namespace reebdex {

struct CollectionRequest {
  std::string name;
  SettingTexts settings;  // as given; the defaults fill in the rest
};

// Errors: "invalid_json" (not a JSON object), "invalid_name" ("name" missing, not a string, or
// holding a '/'), "invalid_setting" ("settings" not an object, an unknown setting, a value of
// the wrong type). Storage checks the rest of the name (printable UTF-8, length), the catalog
// the settings' values.
Result<CollectionRequest> parse_collection_request(std::string_view body);
// "settings" required.
Result<SettingTexts> parse_settings_request(std::string_view body);
// The body of PUT /v1/aliases/{name}, {"collection": "..."}: the collection's name
// ("invalid_name" when missing or not a string).
Result<std::string> parse_alias_request(std::string_view body);
// The body of PATCH .../models/{id}, {"payload": {...} or null}: the new payload (null: none).
// "invalid_payload" when "payload" is missing, neither an object nor null, or too large.
Result<SharedPayload> parse_payload_request(std::string_view body);

}  // namespace reebdex
