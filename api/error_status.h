// The one place where error codes become HTTP statuses. Core, storage and the API itself report
// errors as values with stable codes (core/base/result.h); every response path maps them here.
#pragma once

#include <string_view>

#include "core/base/result.h"

namespace reebdex {

// The HTTP status for an error code (the table is in api/error_status.cpp, and documented in
// api/openapi.yaml, components/responses/Error).
// Unknown codes: mesh_* and reeb_* (a refused input) give 422, anything else 500.
int http_status_for(std::string_view code);
inline int http_status_for(const Error& error) {
  return http_status_for(error.code);
}

// The error code for a status that cpp-httplib produced on its own (a request it could not
// parse, an unknown route, a body over the Content-Length limit...).
const char* error_code_for_status(int status);

}  // namespace reebdex
