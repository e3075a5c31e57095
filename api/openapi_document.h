// The API's contract, api/openapi.yaml, as the daemon serves it: embedded at build time by
// scripts/embed-openapi (the YAML as written, and the same document as JSON), so that the file
// checked against the route table is the one served, with nothing to install beside the binary.
#pragma once

#include <string_view>

namespace reebdex {

std::string_view openapi_yaml();
std::string_view openapi_json();

}  // namespace reebdex
