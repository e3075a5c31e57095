// Every route of the HTTP API (docs/api.md, Routes) in one table: install_routes() registers
// exactly these, the OpenAPI test checks each against api/openapi.yaml, metrics label requests by
// `path`.
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace reebdex {

// Who may call a route: anyone, a search (read) key or the admin key (which may also read).
enum class Access { open, read, write };

enum class RouteId {
  health,
  ready,
  metrics,
  list_collections,
  create_collection,
  get_collection,
  delete_collection,
  list_models,
  add_model,
  get_model,
  put_model,
  delete_model,
  get_model_mesh,
  get_model_charts,
  similar_models,
  search,
  signatures,
  snapshot,
  web_page,
  web_file,
};

struct RouteSpec {
  RouteId id;
  std::string_view method;  // GET, POST, PUT or DELETE
  std::string_view path;    // OpenAPI template: a {name} parameter is one path segment
  Access access;
  bool body;  // takes a request body (a mesh, or JSON)
  std::string_view summary;
};

inline constexpr std::array<RouteSpec, 20> kRoutes{{
    {RouteId::health, "GET", "/health", Access::open, false, "liveness"},
    {RouteId::ready, "GET", "/ready", Access::open, false, "readiness: the index is loaded"},
    {RouteId::metrics, "GET", "/metrics", Access::read, false, "Prometheus metrics"},
    {RouteId::list_collections, "GET", "/v1/collections", Access::read, false, "list collections"},
    {RouteId::create_collection, "POST", "/v1/collections", Access::write, true,
     "create a collection"},
    {RouteId::get_collection, "GET", "/v1/collections/{collection}", Access::read, false,
     "a collection's statistics"},
    {RouteId::delete_collection, "DELETE", "/v1/collections/{collection}", Access::write, false,
     "delete a collection and its models"},
    {RouteId::list_models, "GET", "/v1/collections/{collection}/models", Access::read, false,
     "list models, paged"},
    {RouteId::add_model, "POST", "/v1/collections/{collection}/models", Access::write, true,
     "add a mesh"},
    {RouteId::get_model, "GET", "/v1/collections/{collection}/models/{id}", Access::read, false,
     "a model's summary and charts"},
    {RouteId::put_model, "PUT", "/v1/collections/{collection}/models/{id}", Access::write, true,
     "add or replace a mesh"},
    {RouteId::delete_model, "DELETE", "/v1/collections/{collection}/models/{id}", Access::write,
     false, "delete a model"},
    {RouteId::get_model_mesh, "GET", "/v1/collections/{collection}/models/{id}/mesh", Access::read,
     false, "the stored mesh, as uploaded"},
    {RouteId::get_model_charts, "GET", "/v1/collections/{collection}/models/{id}/charts",
     Access::read, false,
     "a stored model's analysed mesh, per-face charts, Reeb graph, signatures"},
    {RouteId::similar_models, "GET", "/v1/collections/{collection}/models/{id}/similar",
     Access::read, false, "rank the collection against a stored model"},
    {RouteId::search, "POST", "/v1/collections/{collection}/search", Access::read, true,
     "rank the collection against an uploaded mesh"},
    {RouteId::signatures, "POST", "/v1/signatures", Access::read, true,
     "charts and signatures of a mesh, nothing stored"},
    {RouteId::snapshot, "POST", "/v1/snapshot", Access::write, false,
     "a consistent copy of the index file"},
    {RouteId::web_page, "GET", "/", Access::open, false, "the web page (search and chart views)"},
    {RouteId::web_file, "GET", "/web/{file}", Access::open, false, "the web page's scripts"},
}};

// The route's regular expression for cpp-httplib: each {name} becomes one segment, ([^/]+).
std::string route_regex(std::string_view path_template);

// The route whose method and template match a (decoded) request path, or nullptr.
const RouteSpec* find_route(std::string_view method, const std::string& path);
// Whether some route has this path with another method (for 405 rather than 404); fills `allow`
// with the methods that do exist, comma-separated.
bool path_has_other_methods(const std::string& path, std::string* allow);

}  // namespace reebdex
