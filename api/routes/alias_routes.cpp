// The routes of aliases: point a name at a collection (or repoint it), read, list, delete. Every
// collection route also takes an alias in place of the collection's name, except creating,
// changing and deleting a collection (catalog/catalog.h, aliases).
#include "api/collection_request.h"
#include "api/route_call.h"
#include "api/routes/route_groups.h"
#include "api/url_text.h"

namespace reebdex {
namespace {

using nlohmann::json;

json alias_to_json(const std::string& name, const std::string& collection) {
  return {{"name", name}, {"collection", collection}};
}

Result<Reply> list_aliases(Call& call) {
  json out = json::array();
  for (const auto& [name, collection] : call.ctx.catalog.aliases())
    out.push_back(alias_to_json(name, collection));
  return ok({{"aliases", out}});
}

Result<Reply> get_alias(Call& call) {
  auto collection = call.ctx.catalog.alias(call.segment(1));
  if (!collection) return collection.error();
  return ok(alias_to_json(call.segment(1), *collection));
}

// {"collection": "..."}: 201 when the alias is new, 200 when it was repointed.
Result<Reply> put_alias(Call& call) {
  Result<RequestBody> body = call.json_body();
  if (!body) return body.error();
  Result<std::string> collection = parse_alias_request(body->bytes);
  if (!collection) return collection.error();
  auto info = call.ctx.catalog.put_alias(call.segment(1), *collection);
  if (!info) return info.error();
  call.res.set_header("Location", "/v1/aliases/" + percent_encode_segment(info->name));
  return ok(alias_to_json(info->name, info->collection), info->created ? 201 : 200);
}

Result<Reply> delete_alias(Call& call) {
  auto done = call.ctx.catalog.delete_alias(call.segment(1));
  if (!done) return done.error();
  return no_content();
}

constexpr RouteSpec kAliasRoutes[] = {
    {.method = "GET",
     .path = "/v1/aliases",
     .access = Access::read,
     .handler = list_aliases,
     .summary = "list aliases"},
    {.method = "GET",
     .path = "/v1/aliases/{alias}",
     .access = Access::read,
     .handler = get_alias,
     .summary = "the collection an alias points at"},
    {.method = "PUT",
     .path = "/v1/aliases/{alias}",
     .access = Access::write,
     .body = true,
     .handler = put_alias,
     .summary = "point an alias at a collection (atomically)"},
    {.method = "DELETE",
     .path = "/v1/aliases/{alias}",
     .access = Access::write,
     .handler = delete_alias,
     .summary = "delete an alias"},
};

}  // namespace

std::span<const RouteSpec> alias_routes() {
  return kAliasRoutes;
}

}  // namespace reebdex
