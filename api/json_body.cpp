#include "api/json_body.h"

#include <algorithm>
#include <string>

#include "core/base/json_nesting_depth.h"

namespace reebdex {

BodyLimits json_body_limits(const BodyLimits& limits) {
  BodyLimits json = limits;
  json.max_bytes = std::min(limits.max_bytes, kMaxJsonBodyBytes);
  return json;
}

Result<nlohmann::json> parse_json_body(std::string_view body, const char* shape) {
  if (body.size() > kMaxJsonBodyBytes)
    return make_error("body_too_large", "a JSON body may have at most " +
                                            std::to_string(kMaxJsonBodyBytes >> 20) + " MiB");
  if (json_nesting_depth(body) > kMaxJsonBodyDepth)
    return make_error("invalid_json", "a JSON body may nest arrays and objects at most " +
                                          std::to_string(kMaxJsonBodyDepth) + " deep");
  nlohmann::json parsed = nlohmann::json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded() || !parsed.is_object())
    return make_error("invalid_json", std::string("the body must be a JSON object: ") + shape);
  return parsed;
}

}  // namespace reebdex
