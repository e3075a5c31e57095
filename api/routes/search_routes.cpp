// The searches: rank a collection against a stored model or an uploaded mesh, and the charts and
// signatures of an upload (nothing stored).
#include "api/geometry_json.h"
#include "api/model_json.h"
#include "api/route_call.h"
#include "api/routes/route_groups.h"
#include "api/signature_json.h"
#include "core/matching/chart_set.h"
#include "core/matching/ranking.h"

namespace reebdex {
namespace {

using nlohmann::json;

Result<Reply> similar_models(Call& call) {
  const auto start = Clock::now();
  const auto k = int_param(call, "k", call.ctx.limits.default_k, 1, call.ctx.limits.max_k);
  if (!k) return k.error();
  const std::string id = call.segment(2);
  auto collection = snapshot_collection(call, call.segment(1));
  if (!collection) return collection.error();
  const CollectionSnapshot& c = **collection;
  const int at = snapshot_position(c, id);
  if (at < 0) return make_error("model_not_found", "no model '" + id + "' in '" + c.name + "'");
  const auto ranking_start = Clock::now();
  std::vector<RankedModel> ranked =
      rank_models(c.charts[at], c.charts, int(*k) + 1, call.ctx.distance, call.ctx.ranking_threads);
  std::erase_if(ranked, [at](const RankedModel& r) { return r.index == at; });
  if (ranked.size() > std::size_t(*k)) ranked.resize(*k);
  const double ranking_ms = ms_since(ranking_start);
  return ok({{"results", ranked_to_json(ranked, c)},
             {"query",
              {{"id", id},
               {"label", c.labels[at]},
               {"charts", c.charts[at].size()},
               {"disks", c.charts[at].disks.size()},
               {"annuli", c.charts[at].annuli.size()}}},
             {"timings_ms", {{"ranking", ranking_ms}, {"total", ms_since(start)}}}});
}

Result<Reply> search(Call& call) {
  const auto start = Clock::now();
  const auto k = int_param(call, "k", call.ctx.limits.default_k, 1, call.ctx.limits.max_k);
  if (!k) return k.error();
  if (auto collection = snapshot_collection(call, call.segment(1)); !collection)
    return collection.error();
  Result<Upload> upload = read_upload(call);
  if (!upload) return upload.error();
  double analysis_ms = 0;
  Result<MeshAnalysis> analysis = analyse(call, *upload, &analysis_ms);
  if (!analysis) return analysis.error();
  const ChartSet query = chart_set(analysis->signature);
  // The snapshot at ranking time: a write during the analysis is seen, never half of one.
  auto collection = snapshot_collection(call, call.segment(1));
  if (!collection) return collection.error();
  const auto ranking_start = Clock::now();
  const std::vector<RankedModel> ranked = rank_models(query, (*collection)->charts, int(*k),
                                                      call.ctx.distance, call.ctx.ranking_threads);
  const double ranking_ms = ms_since(ranking_start);
  json query_json = query_to_json(*analysis, query);
  query_json["format"] = mesh_format_name(upload->format);
  if (wants_geometry(call))
    if (auto refused = add_geometry(query_json, *analysis, call.ctx.limits.max_geometry_triangles))
      return *refused;
  return ok({{"results", ranked_to_json(ranked, **collection)},
             {"query", query_json},
             {"timings_ms",
              {{"analysis", analysis_ms}, {"ranking", ranking_ms}, {"total", ms_since(start)}}}});
}

Result<Reply> signatures(Call& call) {
  Result<Upload> upload = read_upload(call);
  if (!upload) return upload.error();
  double analysis_ms = 0;
  Result<MeshAnalysis> analysis = analyse(call, *upload, &analysis_ms);
  if (!analysis) return analysis.error();
  json out = analysis_to_json(*analysis);
  out["format"] = mesh_format_name(upload->format);
  if (wants_geometry(call))
    if (auto refused = add_geometry(out, *analysis, call.ctx.limits.max_geometry_triangles))
      return *refused;
  return ok(out);
}

constexpr std::string_view kSimilarParameters[] = {"k"};
constexpr std::string_view kSearchParameters[] = {"k", "format", "filename", "geometry"};
constexpr std::string_view kSignatureParameters[] = {"format", "filename", "geometry"};

constexpr RouteSpec kSearchRoutes[] = {
    {.method = "GET",
     .path = "/v1/collections/{collection}/models/{id}/similar",
     .access = Access::read,
     .query = kSimilarParameters,
     .handler = similar_models,
     .summary = "rank the collection against a stored model"},
    {.method = "POST",
     .path = "/v1/collections/{collection}/search",
     .access = Access::read,
     .body = true,
     .query = kSearchParameters,
     .handler = search,
     .summary = "rank the collection against an uploaded mesh"},
    {.method = "POST",
     .path = "/v1/signatures",
     .access = Access::read,
     .body = true,
     .query = kSignatureParameters,
     .handler = signatures,
     .summary = "charts and signatures of a mesh, nothing stored"},
};

}  // namespace

std::span<const RouteSpec> search_routes() {
  return kSearchRoutes;
}

}  // namespace reebdex
