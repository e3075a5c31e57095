#include "api/collection_request.h"

#include <nlohmann/json.hpp>

#include "api/json_body.h"
#include "api/settings_json.h"
#include "api/url_text.h"
#include "core/base/json_nesting_depth.h"

namespace reebdex {

using nlohmann::json;

Result<CollectionRequest> parse_collection_request(std::string_view body) {
  Result<json> request = parse_json_body(body, "{\"name\": \"...\", \"settings\": {...}}");
  if (!request) return request.error();
  const auto name = request->find("name");
  if (name == request->end() || !name->is_string())
    return make_error("invalid_name", "\"name\" must be a string");
  CollectionRequest out{name->get<std::string>(), {}};
  if (auto problem = invalid_segment_reason(out.name, "a collection name"))
    return make_error("invalid_name", *problem);
  if (const auto settings = request->find("settings"); settings != request->end()) {
    Result<SettingTexts> texts = settings_from_json(*settings);
    if (!texts) return texts.error();
    out.settings = std::move(*texts);
  }
  return out;
}

Result<SettingTexts> parse_settings_request(std::string_view body) {
  Result<json> request = parse_json_body(body, "{\"settings\": {...}}");
  if (!request) return request.error();
  const auto settings = request->find("settings");
  if (settings == request->end())
    return make_error("invalid_setting", "the body must have \"settings\": {...}");
  return settings_from_json(*settings);
}

Result<std::string> parse_alias_request(std::string_view body) {
  Result<json> request = parse_json_body(body, "{\"collection\": \"...\"}");
  if (!request) return request.error();
  const auto collection = request->find("collection");
  if (collection == request->end() || !collection->is_string())
    return make_error("invalid_name", "\"collection\" must be a string");
  return collection->get<std::string>();
}

Result<SharedPayload> parse_payload_request(std::string_view body) {
  // Before the parse and the dump below: one level more for the body's own object.
  if (json_nesting_depth(body) > kMaxPayloadDepth + 1)
    return make_error("invalid_payload", "a payload may nest arrays and objects at most " +
                                             std::to_string(kMaxPayloadDepth) + " deep");
  Result<json> request = parse_json_body(body, "{\"payload\": {...}}");
  if (!request) return request.error();
  const auto payload = request->find("payload");
  if (payload == request->end() || !(payload->is_object() || payload->is_null()))
    return make_error("invalid_payload", "\"payload\" must be a JSON object, or null to remove it");
  if (payload->is_null()) return SharedPayload();
  return parse_payload(payload->dump());
}

}  // namespace reebdex
