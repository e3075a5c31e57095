// The routes of collections: list, create (with settings), a collection's statistics and
// settings, a change of settings (a reindex), delete.
#include "api/collection_request.h"
#include "api/model_json.h"
#include "api/route_call.h"
#include "api/routes/route_groups.h"
#include "api/url_text.h"

namespace reebdex {
namespace {

using nlohmann::json;

Result<Reply> list_collections(Call& call) {
  auto list = call.ctx.catalog.collections();
  if (!list) return list.error();
  json out = json::array();
  for (const CollectionInfo& c : *list) out.push_back(collection_to_json(c));
  return ok({{"collections", out}});
}

// {"name", "settings": {...}}: omitted settings take the daemon's defaults.
Result<Reply> create_collection(Call& call) {
  Result<RequestBody> body = call.json_body();
  if (!body) return body.error();
  Result<CollectionRequest> request = parse_collection_request(body->bytes);
  if (!request) return request.error();
  auto info = call.ctx.catalog.create_collection(request->name, request->settings);
  if (!info) return info.error();
  call.res.set_header("Location", "/v1/collections/" + percent_encode_segment(request->name));
  return ok(collection_to_json(*info), 201);
}

// The damaged models named in a collection's answer, at most (the count is always whole).
constexpr std::size_t kDamagedListed = 100;

Result<Reply> get_collection(Call& call) {
  auto view = call.ctx.catalog.collection(call.segment(1));
  if (!view) return view.error();
  json out = collection_to_json(view->info);
  out["charts"] = view->disks + view->annuli;
  out["disks"] = view->disks;
  out["annuli"] = view->annuli;
  out["damaged_models"] = view->damaged;
  json damaged = json::array();
  for (const DamagedModel& d : view->damaged_models)
    if (damaged.size() < kDamagedListed) damaged.push_back({{"id", d.id}, {"reason", d.reason}});
  out["damaged"] = std::move(damaged);
  out["ranking"] = setting_text(view->info.settings, "ranking");
  out["term_weights"] = term_weights_to_json(view->weights);
  return ok(out);
}

// {"settings": {...}}: the collection reindexed with these changed (searches go on meanwhile).
Result<Reply> update_collection(Call& call) {
  Result<RequestBody> body = call.json_body();
  if (!body) return body.error();
  Result<SettingTexts> changes = parse_settings_request(body->bytes);
  if (!changes) return changes.error();
  auto report = call.ctx.catalog.reindex(call.segment(1), *changes);
  if (!report) return report.error();
  json out = collection_to_json(report->info);
  out["reindex"] = {{"models", report->models},
                    {"analyses", report->analyses},
                    {"changed_settings", report->changed_settings},
                    {"seconds", report->seconds}};
  return ok(out);
}

Result<Reply> delete_collection(Call& call) {
  auto done = call.ctx.catalog.delete_collection(call.segment(1));
  if (!done) return done.error();
  return no_content();
}

constexpr RouteSpec kCollectionRoutes[] = {
    {.method = "GET",
     .path = "/v1/collections",
     .access = Access::read,
     .handler = list_collections,
     .summary = "list collections"},
    {.method = "POST",
     .path = "/v1/collections",
     .access = Access::write,
     .body = true,
     .handler = create_collection,
     .summary = "create a collection"},
    {.method = "GET",
     .path = "/v1/collections/{collection}",
     .access = Access::read,
     .handler = get_collection,
     .summary = "a collection's statistics"},
    {.method = "PATCH",
     .path = "/v1/collections/{collection}",
     .access = Access::write,
     .body = true,
     .handler = update_collection,
     .summary = "change a collection's settings: every model reindexed"},
    {.method = "DELETE",
     .path = "/v1/collections/{collection}",
     .access = Access::write,
     .handler = delete_collection,
     .summary = "delete a collection and its models"},
};

}  // namespace

std::span<const RouteSpec> collection_routes() {
  return kCollectionRoutes;
}

}  // namespace reebdex
