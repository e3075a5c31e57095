// The searches: by an uploaded mesh, by a stored model, and the signatures of an upload.
#include <algorithm>
#include <chrono>

#include "catalog/catalog.h"

namespace reebdex {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

Result<SearchAnswer> Catalog::search(const std::string& collection, std::string_view bytes,
                                     MeshFormat format, int k) {
  const auto before = published(collection);
  if (!before) return before.error();
  SearchAnswer answer;
  Result<MeshAnalysis> analysis =
      analyse(bytes, format, (*before)->settings.analysis, &answer.analysis_ms);
  if (!analysis) return analysis.error();
  answer.analysis = std::move(*analysis);
  answer.query = chart_set(answer.analysis.signature, answer.analysis.spectrum);
  // Ranked against the collection as it is now, so that a write during the analysis is seen;
  // unless a reindex changed its settings meanwhile: the query's charts are those of the old
  // settings, and so are the charts of the snapshot taken before.
  const auto now = published(collection);
  if (!now) return now.error();
  answer.collection =
      (*now)->settings_generation == (*before)->settings_generation ? *now : *before;
  const auto ranking_start = std::chrono::steady_clock::now();
  answer.ranked = rank_models(answer.query, answer.collection->charts, k,
                              answer.collection->settings.distance, options.ranking_threads);
  answer.ranking_ms = ms_since(ranking_start);
  return answer;
}

Result<SimilarAnswer> Catalog::similar(const std::string& collection, const std::string& id,
                                       int k) {
  SimilarAnswer answer;
  const auto found = published(collection);
  if (!found) return found.error();
  answer.collection = *found;
  const CollectionSnapshot& c = *answer.collection;
  const auto at = std::find(c.ids.begin(), c.ids.end(), id);
  if (at == c.ids.end())
    return make_error("model_not_found", "no model '" + id + "' in '" + c.name + "'");
  answer.query = int(at - c.ids.begin());
  const auto start = std::chrono::steady_clock::now();
  answer.ranked = rank_models(c.charts[std::size_t(answer.query)], c.charts, k + 1,
                              c.settings.distance, options.ranking_threads);
  std::erase_if(answer.ranked, [&](const RankedModel& r) { return r.index == answer.query; });
  if (answer.ranked.size() > std::size_t(k)) answer.ranked.resize(std::size_t(k));
  answer.ranking_ms = ms_since(start);
  return answer;
}

Result<MeshAnalysis> Catalog::signatures(std::string_view bytes, MeshFormat format, double* ms) {
  return analyse(bytes, format, options.defaults.analysis, ms);
}

}  // namespace reebdex
