// The routes of each resource, each group defined beside its handlers in api/routes/; the route
// table (api/route_table.h) is these groups joined, in this order.
#pragma once

#include <span>

#include "api/route_table.h"

namespace reebdex {

// /health, /ready, /metrics, the web page / and its files /web/{file}.
std::span<const RouteSpec> daemon_routes();
// /v1/collections and /v1/collections/{collection}.
std::span<const RouteSpec> collection_routes();
// /v1/collections/{collection}/models, a model, its mesh and its charts.
std::span<const RouteSpec> model_routes();
// The searches: by a stored model (.../similar), by an upload (.../search), and /v1/signatures.
std::span<const RouteSpec> search_routes();
// /v1/snapshot.
std::span<const RouteSpec> snapshot_routes();
// /v1/aliases and /v1/aliases/{alias}.
std::span<const RouteSpec> alias_routes();
// /v1/collections/{collection}/import, /v1/tasks and /v1/tasks/{task}.
std::span<const RouteSpec> import_routes();

}  // namespace reebdex
