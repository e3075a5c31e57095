// Every JSON request body (collections, settings, aliases, payloads) goes through here before
// nlohmann::json sees it. nlohmann builds a nested value per bracket and a node per element: 8 MiB
// of `[` grew the daemon by about 616 MB. So a JSON body is read up to a small limit of its own,
// and its nesting is measured by a scan that allocates nothing before it is parsed.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string_view>

#include "api/request_body.h"
#include "core/base/result.h"

namespace reebdex {

// The largest JSON body: the bodies are a name, settings or a payload (16 KiB at most), so 1 MiB
// is far above any of them, and its parse stays within tens of megabytes whatever it holds.
constexpr std::size_t kMaxJsonBodyBytes = std::size_t(1) << 20;
// The deepest nesting of arrays and objects in a JSON body. A payload has its own, smaller limit
// (kMaxPayloadDepth, one level less than this leaves room for).
constexpr int kMaxJsonBodyDepth = 64;

// The daemon's body limits with max_bytes lowered to kMaxJsonBodyBytes (413 past it).
BodyLimits json_body_limits(const BodyLimits& limits);

// The body as a JSON object. Errors: "body_too_large" over kMaxJsonBodyBytes, "invalid_json" for
// nesting deeper than kMaxJsonBodyDepth (found before parsing), text that is not JSON, or JSON that
// is not an object (`shape` says what was expected).
Result<nlohmann::json> parse_json_body(std::string_view body, const char* shape);

}  // namespace reebdex
