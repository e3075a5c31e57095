// The searches: by an uploaded mesh, by a stored model, and the signatures of an upload.
#include <algorithm>
#include <chrono>

#include "catalog/catalog.h"
#include "core/matching/part_matcher.h"
#include "core/pipeline/analysis_chart_set.h"
#include "storage/not_found_errors.h"

namespace reebdex {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// The scope's page of the ranking of `query` against the models it admits; `skip` (a stored
// model's own position) is left out of the answer.
std::vector<RankedModel> ranked_page(const ChartSet& query, const CollectionSnapshot& c,
                                     const ModelDistanceOptions& distance, const SearchScope& scope,
                                     int threads, int skip = -1) {
  const std::vector<std::uint8_t> admitted = admitted_models(c.models, scope);
  const int wanted = scope.offset + scope.k + (skip >= 0 ? 1 : 0);
  std::vector<RankedModel> ranked =
      rank_models(query, c.models.chart_sets(), wanted, mode_distance(scope.mode, distance),
                  threads, nullptr, admitted);
  std::erase_if(ranked, [&](const RankedModel& r) { return r.index == skip; });
  ranked.erase(ranked.begin(), ranked.begin() + std::min<std::ptrdiff_t>(
                                                    scope.offset, std::ptrdiff_t(ranked.size())));
  if (ranked.size() > std::size_t(scope.k)) ranked.resize(std::size_t(scope.k));
  return ranked;
}

}  // namespace

ModelDistanceOptions Catalog::ranking_distance(const CollectionSnapshot& c, MatchMode mode,
                                               std::optional<TermWeights>& weights, int threads) {
  ModelDistanceOptions distance = c.settings.distance;
  if (mode == MatchMode::partial) return distance;
  weights = term_weights_.weights(c, threads);
  distance.rigid_weight = weights->rigid_weight;
  return distance;
}

Result<SearchAnswer> Catalog::search(const std::string& name, std::string_view bytes,
                                     MeshFormat format, const SearchScope& scope) {
  const std::string collection = resolved(name);  // an alias reads its collection
  const auto before = published(collection);
  if (!before) return before.error();
  const auto place = searches_.enter(options.searches);  // the analysis, then the ranking
  if (!place) return place.error();
  SearchAnswer answer;
  const AnalysisOptions& settings = (*before)->settings.analysis;
  Result<MeshAnalysis> analysis = analyse(
      bytes, format, scope.mode == MatchMode::partial ? part_analysis_options(settings) : settings,
      &answer.analysis_ms);
  if (!analysis) return analysis.error();
  answer.analysis = std::move(*analysis);
  answer.query =
      analysis_chart_set(answer.analysis, sample_scale((*before)->settings.distance.metric));
  // Ranked against the collection as it is now, so that a write during the analysis is seen;
  // unless a reindex changed its settings meanwhile (the query's charts are those of the old
  // settings, and so are the charts of the snapshot taken before), or the collection was deleted
  // meanwhile (an alias repointed, then its old collection dropped; or another made with its
  // name, which has a settings generation of its own): the answer is then that of
  // the collection as it was when the search began.
  const auto now = published(collection);
  const bool same = now && version_of(**now) == version_of(**before);
  answer.collection = same ? *now : *before;
  if (scope.mode == MatchMode::partial)
    if (auto refused = part_query_error(answer.query)) return *refused;
  // The weights' measure (under ranking auto, now and then) is part of the ranking's time.
  const auto ranking_start = std::chrono::steady_clock::now();
  const int threads = answer.ranking_threads = place->threads();
  const ModelDistanceOptions distance =
      ranking_distance(*answer.collection, scope.mode, answer.weights, threads);
  answer.ranked = ranked_page(answer.query, *answer.collection, distance, scope, threads);
  answer.ranking_ms = ms_since(ranking_start);
  return answer;
}

Result<SimilarAnswer> Catalog::similar(const std::string& name, const std::string& id,
                                       const SearchScope& scope) {
  const std::string collection = resolved(name);  // an alias reads its collection
  SimilarAnswer answer;
  const auto found = published(collection);
  if (!found) return found.error();
  answer.collection = *found;
  const CollectionSnapshot& c = *answer.collection;
  const std::optional<std::size_t> at = c.models.position_of(id);
  if (!at) return model_not_found(c.name, id);
  answer.query = int(*at);
  if (scope.mode == MatchMode::partial)
    if (auto refused = part_query_error(c.models.charts(*at))) return *refused;
  const auto place = searches_.enter(options.searches);
  if (!place) return place.error();
  const auto start = std::chrono::steady_clock::now();
  const int threads = answer.ranking_threads = place->threads();
  const ModelDistanceOptions distance = ranking_distance(c, scope.mode, answer.weights, threads);
  answer.ranked = ranked_page(c.models.charts(*at), c, distance, scope, threads, answer.query);
  answer.ranking_ms = ms_since(start);
  return answer;
}

Result<MeshAnalysis> Catalog::signatures(std::string_view bytes, MeshFormat format, double* ms) {
  return analyse(bytes, format, options.defaults.analysis, ms);
}

}  // namespace reebdex
