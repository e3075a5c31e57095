// The HTTP API (docs/api.md) on a cpp-httplib server: the routes of api/route_table.h, keys,
// body limits, JSON errors on every path (unknown routes and exceptions included), metrics and
// one log line per request. Thin: parse, call core and storage, serialise.
#pragma once

#include <httplib.h>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "api/admission_queue.h"
#include "api/auth.h"
#include "api/http_server.h"
#include "api/metrics.h"
#include "api/origin_policy.h"
#include "api/request_body.h"
#include "catalog/catalog.h"
#include "catalog/import_tasks.h"
#include "storage/model_index.h"

namespace reebdex {

struct ApiLimits {
  BodyLimits body;  // max_bytes: 64 MiB by default
  int default_k = 10, max_k = 1000;
  std::int64_t default_page = 100, max_page = 1000;
  // ?geometry=1 is refused (422 geometry_too_large) past this many triangles: about 50 bytes of
  // JSON each, so 50 MB at most, where a 2M-vertex mesh made 214 MB (see README).
  std::size_t max_geometry_triangles = 1'000'000;
};

struct ApiContext {
  ApiContext(ModelIndex& index, std::string db_path, int concurrent_analyses = 0);

  ModelIndex& index;
  // Every use case the routes serve, analysing through analyse_for_request (its options: the
  // defaults of new collections, ranking and reindex threads, set before serving).
  Catalog catalog;
  std::string db_path;   // POST /v1/snapshot writes its copy next to it, then removes it
  std::string web_root;  // the built web page (index.html and its scripts), served at / and /web/
  ApiLimits limits;
  ApiKeys keys;
  OriginPolicy origins;  // Host and Origin rules, CORS (api/origin_policy.h)
  Metrics metrics;
  std::atomic<bool> ready{false};  // /ready answers 503 until set, and again once stopping
  // One line per request (method, path, status, milliseconds; never a header's content), or
  // nothing when empty.
  std::function<void(const std::string&)> log;
  // Mesh analyses running at once (each takes a core and memory in proportion to the mesh);
  // further requests wait their turn, first come first served.
  std::unique_ptr<AdmissionQueue> analysis_slots;
  // An analysis running longer is stopped and answered 503 analysis_timeout; 0: no limit.
  double max_analysis_seconds = 0;
  // Whether the client of the request this thread serves has closed its connection: the
  // analysis is then abandoned (checked about every millisecond of its work, so it must be cheap).
  std::function<bool()> client_gone = [] { return false; };
  // request_timeout when the body of the request this thread serves came too slowly and its
  // reading was given up (api/http_server.h), so that its answer says so.
  std::function<std::optional<Error>()> body_too_slow = [] { return std::optional<Error>(); };
  // The import tasks (POST .../import), storing through `catalog`; stopped before the index
  // closes.
  std::unique_ptr<ImportTasks> imports;
};

// Registers every route of route_table(), and the pre-routing, Expect: 100-continue, error,
// exception and logging handlers, and the Content-Length payload limit. `context` must outlive
// `server`'s serving.
void install_routes(httplib::Server& server, ApiContext& context);

// The daemon's head checks on `server` (api/request_head.h), with 405's Allow from the route
// table, and each refusal logged and counted like any answer.
void install_head_checks(HttpServer& server, ApiContext& context);

}  // namespace reebdex
