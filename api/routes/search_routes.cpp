// The searches: rank a collection against a stored model or an uploaded mesh, and the charts and
// signatures of an upload (nothing stored).
#include "api/geometry_json.h"
#include "api/model_json.h"
#include "api/route_call.h"
#include "api/routes/route_groups.h"
#include "api/signature_json.h"

namespace reebdex {
namespace {

using nlohmann::json;

// The deepest a search pages: ranking keeps offset + k models in full, matches and all.
constexpr long long kMaxOffset = 10'000;

// ?k=, ?offset=, every ?label= and every ?filter=key:value (split at the first ':', so a value
// may hold ':' and a key may not).
Result<SearchScope> search_scope(const Call& call) {
  const auto k = int_param(call, "k", call.ctx.limits.default_k, 1, call.ctx.limits.max_k);
  if (!k) return k.error();
  const auto offset = int_param(call, "offset", 0, 0, kMaxOffset);
  if (!offset) return offset.error();
  SearchScope scope{static_cast<int>(*k)};
  scope.offset = int(*offset);
  if (call.req.has_param("mode")) {
    const auto mode = match_mode_named(call.req.get_param_value("mode"));
    if (!mode) return make_error("invalid_parameter", "?mode= must be global or partial");
    scope.mode = *mode;
  }
  for (std::size_t i = 0; i < call.req.get_param_value_count("label"); ++i)
    scope.labels.push_back(call.req.get_param_value("label", i));
  for (std::size_t i = 0; i < call.req.get_param_value_count("filter"); ++i) {
    const std::string filter = call.req.get_param_value("filter", i);
    const std::size_t colon = filter.find(':');
    if (colon == std::string::npos || colon == 0)
      return make_error("invalid_parameter",
                        "?filter= must be key:value (a payload's top-level key, then its value)");
    scope.filters.emplace_back(filter.substr(0, colon), filter.substr(colon + 1));
  }
  return scope;
}

Result<Reply> similar_models(Call& call) {
  const auto start = Clock::now();
  const auto scope = search_scope(call);
  if (!scope) return scope.error();
  auto answer = call.ctx.catalog.similar(call.segment(1), call.segment(2), *scope);
  if (!answer) return answer.error();
  const CollectionSnapshot& c = *answer->collection;
  const std::size_t at = std::size_t(answer->query);
  return ok({{"collection", c.name},  // the one ranked, when the path names an alias
             {"mode", match_mode_name(scope->mode)},
             {"offset", scope->offset},
             {"results", ranked_to_json(answer->ranked, c)},
             {"weights", term_weights_to_json(answer->weights)},
             {"query",
              {{"id", c.models.id(at)},
               {"label", c.models.label(at)},
               {"charts", c.models.charts(at).size()},
               {"disks", c.models.charts(at).disks.size()},
               {"annuli", c.models.charts(at).annuli.size()}}},
             {"ranking_threads", answer->ranking_threads},
             {"timings_ms", {{"ranking", answer->ranking_ms}, {"total", ms_since(start)}}}});
}

Result<Reply> search(Call& call) {
  const auto start = Clock::now();
  const auto scope = search_scope(call);
  if (!scope) return scope.error();
  // Before the body is read: a missing collection costs no upload.
  if (auto missing = call.ctx.catalog.check_collection(call.segment(1))) return *missing;
  Result<Upload> upload = read_upload(call);
  if (!upload) return upload.error();
  auto answer =
      call.ctx.catalog.search(call.segment(1), upload->body.bytes, upload->format, *scope);
  if (!answer) return answer.error();
  json query_json = query_to_json(answer->analysis, answer->query);
  query_json["format"] = mesh_format_name(upload->format);
  if (wants_geometry(call))
    if (auto refused =
            add_geometry(query_json, answer->analysis, call.ctx.limits.max_geometry_triangles))
      return *refused;
  return ok({{"collection", answer->collection->name},
             {"mode", match_mode_name(scope->mode)},
             {"offset", scope->offset},
             {"results", ranked_to_json(answer->ranked, *answer->collection)},
             {"weights", term_weights_to_json(answer->weights)},
             {"query", query_json},
             {"ranking_threads", answer->ranking_threads},
             {"timings_ms",
              {{"analysis", answer->analysis_ms},
               {"ranking", answer->ranking_ms},
               {"total", ms_since(start)}}}});
}

Result<Reply> signatures(Call& call) {
  Result<Upload> upload = read_upload(call);
  if (!upload) return upload.error();
  double analysis_ms = 0;
  Result<MeshAnalysis> analysis =
      call.ctx.catalog.signatures(upload->body.bytes, upload->format, &analysis_ms);
  if (!analysis) return analysis.error();
  json out = analysis_to_json(*analysis);
  out["format"] = mesh_format_name(upload->format);
  if (wants_geometry(call))
    if (auto refused = add_geometry(out, *analysis, call.ctx.limits.max_geometry_triangles))
      return *refused;
  return ok(out);
}

constexpr std::string_view kSimilarParameters[] = {"k", "offset", "label", "filter", "mode"};
constexpr std::string_view kSearchParameters[] = {"k",    "offset", "label",    "filter",
                                                  "mode", "format", "filename", "geometry"};
constexpr std::string_view kFilters[] = {"label", "filter"};
constexpr std::string_view kSignatureParameters[] = {"format", "filename", "geometry"};

constexpr RouteSpec kSearchRoutes[] = {
    {.method = "GET",
     .path = "/v1/collections/{collection}/models/{id}/similar",
     .access = Access::read,
     .query = kSimilarParameters,
     .repeatable = kFilters,
     .handler = similar_models,
     .summary = "rank the collection against a stored model"},
    {.method = "POST",
     .path = "/v1/collections/{collection}/search",
     .access = Access::read,
     .body = true,
     .mesh = true,
     .query = kSearchParameters,
     .repeatable = kFilters,
     .handler = search,
     .summary = "rank the collection against an uploaded mesh"},
    {.method = "POST",
     .path = "/v1/signatures",
     .access = Access::read,
     .body = true,
     .mesh = true,
     .query = kSignatureParameters,
     .handler = signatures,
     .summary = "charts and signatures of a mesh, nothing stored"},
};

}  // namespace

std::span<const RouteSpec> search_routes() {
  return kSearchRoutes;
}

}  // namespace reebdex
