// The routes of collections: list, create, a collection's statistics, delete.
#include "api/collection_request.h"
#include "api/model_json.h"
#include "api/route_call.h"
#include "api/routes/route_groups.h"
#include "api/url_text.h"

namespace reebdex {
namespace {

using nlohmann::json;

Result<Reply> list_collections(Call& call) {
  auto list = call.ctx.index.collections();
  if (!list) return list.error();
  json out = json::array();
  for (const CollectionInfo& c : *list) out.push_back(collection_to_json(c));
  return ok({{"collections", out}});
}

Result<Reply> create_collection(Call& call) {
  Result<RequestBody> body = call.body();
  if (!body) return body.error();
  Result<CollectionRequest> request = parse_collection_request(body->bytes);
  if (!request) return request.error();
  const std::string& name = request->name;
  auto info = call.ctx.index.create_collection(name);
  if (!info) return info.error();
  call.res.set_header("Location", "/v1/collections/" + percent_encode_segment(name));
  return ok(collection_to_json(*info), 201);
}

Result<Reply> get_collection(Call& call) {
  const std::string name = call.segment(1);
  auto info = call.ctx.index.collection(name);
  if (!info) return info.error();
  json out = collection_to_json(*info);
  std::size_t disks = 0, annuli = 0;
  if (const auto c = call.ctx.index.snapshot()->find(name)) {
    for (const ChartSet& s : c->charts) {
      disks += s.disks.size();
      annuli += s.annuli.size();
    }
  }
  out["charts"] = disks + annuli;
  out["disks"] = disks;
  out["annuli"] = annuli;
  return ok(out);
}

Result<Reply> delete_collection(Call& call) {
  auto done = call.ctx.index.delete_collection(call.segment(1));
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
