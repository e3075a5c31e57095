// libFuzzer target: arbitrary bytes as every JSON request body the API parses: POST
// /v1/collections ({"name": ..., "settings": {...}}), parsed by parse_collection_request and
// then checked by storage's check_name, and PATCH /v1/collections/{c} ({"settings": {...}}),
// parsed by parse_settings_request; the settings of both applied as the catalog applies them;
// and a model's payload, as PATCH .../models/{id} sends it ({"payload": {...}},
// parse_payload_request) and as an upload does (?payload=, parse_payload). A new JSON body gets
// its parser called here too.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "api/collection_request.h"
#include "fuzz/fuzz_contract.h"
#include "storage/name_validation.h"

namespace reebdex {
namespace {

// Settings that parsed apply or fail with invalid_setting, never anything else.
void apply_settings(const SettingTexts& texts) {
  CollectionSettings settings;
  if (const auto refused = set_settings(settings, texts))
    fuzz_require(refused->code == "invalid_setting",
                 "set_settings fails only with invalid_setting");
}

void fuzz_settings_request(std::string_view body) {
  const Result<SettingTexts> texts = parse_settings_request(body);
  if (!texts) {
    fuzz_require(is_one_of(texts.error().code, {"invalid_json", "invalid_setting"}),
                 "parse_settings_request fails only with its documented codes");
    return;
  }
  apply_settings(*texts);
}

void fuzz_collection_request(std::string_view body) {
  const Result<CollectionRequest> request = parse_collection_request(body);
  if (!request) {
    fuzz_require(
        is_one_of(request.error().code, {"invalid_json", "invalid_name", "invalid_setting"}),
        "parse_collection_request fails only with its documented codes");
    return;
  }
  apply_settings(request->settings);
  fuzz_require(request->name.find('/') == std::string::npos, "a parsed name holds no '/'");
  if (const auto refused = check_name(request->name, "collection name"))
    fuzz_require(refused->code == "invalid_name", "check_name fails only with invalid_name");
}

// A payload parsed is an object within the cap whose members filters can find, and parsing its own
// text again gives it back unchanged (what a load does with what a write stored).
void check_payload(const SharedPayload& payload) {
  if (!payload) return;
  fuzz_require(payload->json.size() <= kMaxPayloadBytes, "a stored payload is within the cap");
  fuzz_require(std::is_sorted(payload->fields.begin(), payload->fields.end()),
               "a payload's fields are sorted for matches()");
  for (const auto& [key, value] : payload->fields)
    fuzz_require(payload->matches(key, value), "a payload matches each of its own fields");
  const Result<SharedPayload> again = parse_payload(payload->json);
  fuzz_require(again && *again && (*again)->json == payload->json &&
                   (*again)->fields == payload->fields,
               "a payload's stored text parses back to the same payload");
}

void fuzz_payloads(std::string_view body) {
  const Result<SharedPayload> patched = parse_payload_request(body);
  if (patched)
    check_payload(*patched);
  else
    fuzz_require(is_one_of(patched.error().code, {"invalid_json", "invalid_payload"}),
                 "parse_payload_request fails only with its documented codes");
  const Result<SharedPayload> uploaded = parse_payload(body);
  if (uploaded)
    check_payload(*uploaded);
  else
    fuzz_require(uploaded.error().code == "invalid_payload",
                 "parse_payload fails only with invalid_payload");
}

}  // namespace
}  // namespace reebdex

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  reebdex::fuzz_collection_request(body);
  reebdex::fuzz_settings_request(body);
  reebdex::fuzz_payloads(body);
  return 0;
}
