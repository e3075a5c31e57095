#include "api/collection_request.h"

#include <nlohmann/json.hpp>

#include "api/url_text.h"

namespace reebdex {

Result<CollectionRequest> parse_collection_request(std::string_view body) {
  using nlohmann::json;
  const json request = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (request.is_discarded() || !request.is_object())
    return make_error("invalid_json", "the body must be a JSON object: {\"name\": \"...\"}");
  const auto name = request.find("name");
  if (name == request.end() || !name->is_string())
    return make_error("invalid_name", "\"name\" must be a string");
  CollectionRequest out{name->get<std::string>()};
  if (auto problem = invalid_segment_reason(out.name, "a collection name"))
    return make_error("invalid_name", *problem);
  return out;
}

}  // namespace reebdex
