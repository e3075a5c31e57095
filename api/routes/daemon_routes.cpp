// The routes of the daemon itself: health, readiness, metrics, the API's contract, and the web
// page's files.
#include "api/openapi_document.h"
#include "api/route_call.h"
#include "api/routes/route_groups.h"
#include "api/web_files.h"

namespace reebdex {
namespace {

using nlohmann::json;

Result<Reply> health(Call&) {
  return ok({{"status", "ok"}});
}

Result<Reply> ready(Call& call) {
  if (!call.ctx.ready.load())
    return make_error("not_ready", "the index is not loaded, or the daemon is stopping");
  const auto snapshot = call.ctx.index.snapshot();
  std::size_t models = 0;
  for (const auto& c : snapshot->collections) models += c->models.size();
  return ok(
      {{"status", "ready"}, {"collections", snapshot->collections.size()}, {"models", models}});
}

Result<Reply> metrics(Call& call) {
  call.res.status = 200;
  const SearchAdmission& searches = call.ctx.catalog.search_places();
  call.res.set_content(call.ctx.metrics.prometheus(*call.ctx.index.snapshot(), call.ctx.ready,
                                                   {searches.running(), searches.waiting()}),
                       "text/plain; version=0.0.4; charset=utf-8");
  return Reply{200, json(), true};
}

Result<Reply> openapi_document(Call& call, std::string_view text, const char* type) {
  call.res.status = 200;
  call.res.set_header("Cache-Control", "no-cache");
  call.res.set_content(std::string(text), type);
  return Reply{200, json(), true};
}

Result<Reply> openapi_as_yaml(Call& call) {
  return openapi_document(call, openapi_yaml(), "application/yaml");
}

Result<Reply> openapi_as_json(Call& call) {
  return openapi_document(call, openapi_json(), "application/json");
}

Result<Reply> send_web_file(Call& call, const std::string& name) {
  Result<WebFile> file = read_web_file(call.ctx.web_root, name);
  if (!file) return file.error();
  call.res.status = 200;
  call.res.set_header("Cache-Control", "no-cache");
  set_uncompressed_content(call.res, std::move(file->bytes), file->content_type.c_str());
  return Reply{200, json(), true};
}

Result<Reply> web_page(Call& call) {
  return send_web_file(call, "index.html");
}

Result<Reply> web_file(Call& call) {
  return send_web_file(call, call.segment(1));
}

constexpr RouteSpec kDaemonRoutes[] = {
    {.method = "GET",
     .path = "/health",
     .access = Access::open,
     .handler = health,
     .summary = "liveness"},
    {.method = "GET",
     .path = "/ready",
     .access = Access::open,
     .handler = ready,
     .summary = "readiness: the index is loaded"},
    {.method = "GET",
     .path = "/metrics",
     .access = Access::read,
     .handler = metrics,
     .summary = "Prometheus metrics"},
    {.method = "GET",
     .path = "/v1/openapi.yaml",
     .access = Access::open,
     .handler = openapi_as_yaml,
     .summary = "this contract, as YAML"},
    {.method = "GET",
     .path = "/v1/openapi.json",
     .access = Access::open,
     .handler = openapi_as_json,
     .summary = "this contract, as JSON"},
    {.method = "GET",
     .path = "/",
     .access = Access::open,
     .handler = web_page,
     .summary = "the web page (search and chart views)"},
    {.method = "GET",
     .path = "/web/{file}",
     .access = Access::open,
     .handler = web_file,
     .summary = "the web page's scripts"},
};

}  // namespace

std::span<const RouteSpec> daemon_routes() {
  return kDaemonRoutes;
}

}  // namespace reebdex
