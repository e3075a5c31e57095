// The JSON body of POST /v1/collections, {"name": "..."}, parsed into what the route needs.
// Members other than "name" are ignored. Never throws, whatever the bytes.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"

namespace reebdex {

struct CollectionRequest {
  std::string name;
};

// Errors: "invalid_json" (not a JSON object), "invalid_name" ("name" missing, not a string, or
// holding a '/'). Storage checks the rest of the name (printable UTF-8, length).
Result<CollectionRequest> parse_collection_request(std::string_view body);

}  // namespace reebdex
