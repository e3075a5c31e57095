// Every route of the HTTP API (docs/api.md, Routes) in one table, each with its handler and the
// query parameters it takes: install_routes() registers exactly these, the OpenAPI test checks
// each against api/openapi.yaml, metrics label requests by `path`, 404 and 405 are told apart by
// it. Each resource's routes are defined beside their handlers, in api/routes/*_routes.cpp.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "core/base/result.h"

namespace reebdex {

// Who may call a route: anyone, a search (read) key or the admin key (which may also read).
enum class Access { open, read, write };

struct Call;   // api/route_call.h
struct Reply;  // api/route_call.h
using Handler = Result<Reply> (*)(Call&);

struct RouteSpec {
  std::string_view method;  // GET, POST, PUT, PATCH or DELETE
  std::string_view path;    // OpenAPI template: a {name} parameter is one path segment
  Access access = Access::read;
  bool body = false;  // takes a request body (a mesh, or JSON)
  bool mesh = false;  // the body is a mesh (or meshes): none at all is "mesh_missing", not 411
  // Every query parameter the handler reads; any other is refused with 400 invalid_parameter.
  std::span<const std::string_view> query = {};
  // Those of `query` that may be given more than once (filters); any other twice is refused.
  std::span<const std::string_view> repeatable = {};
  Handler handler = nullptr;
  std::string_view summary;
};

// The table, resource after resource; the same span (and addresses) every time.
std::span<const RouteSpec> route_table();

// The route's regular expression for cpp-httplib: each {name} becomes one segment, ([^/]+).
std::string route_regex(std::string_view path_template);

// The route whose method and template match a (decoded) request path, or nullptr.
const RouteSpec* find_route(std::string_view method, const std::string& path);
// Whether some route has this path with another method (for 405 rather than 404); fills `allow`
// with the methods that do exist, comma-separated.
bool path_has_other_methods(const std::string& path, std::string* allow);

}  // namespace reebdex
