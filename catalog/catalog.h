// The use cases of reebdex, one call each, for the HTTP API and the command line alike: the
// collections and their settings, the models, the searches, reindexing and the index copy.
// Between api/ + server/ above (which parse, call one of these and serialise) and storage/ +
// core/ below. Knows nothing of HTTP. See docs/api.md (layers) and docs/storage.md (settings).
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "catalog/search_admission.h"
#include "catalog/search_scope.h"
#include "catalog/term_weights.h"
#include "catalog/write_gate.h"
#include "core/base/result.h"
#include "core/matching/ranking.h"
#include "core/pipeline/collection_settings.h"
#include "core/pipeline/mesh_analysis.h"
#include "storage/model_index.h"

namespace reebdex {

// How a mesh is analysed: the daemon queues each analysis for a slot and stops it at its time
// limit; the command line runs it at once. `ms` gets the analysis's own time.
using MeshAnalyser = std::function<Result<MeshAnalysis>(
    std::string_view bytes, MeshFormat format, const AnalysisOptions& options, double* ms)>;
Result<MeshAnalysis> analyse_at_once(std::string_view bytes, MeshFormat format,
                                     const AnalysisOptions& options, double* ms);

struct CatalogOptions {
  CollectionSettings defaults;  // of new collections, and of signatures() (no collection)
  // The searches at once and the ranking threads they share (catalog/search_admission.h).
  SearchLimits searches;
  int reindex_threads = 0;  // analyses at once during a reindex: 0 = the machine's cores
};

struct CollectionView {
  CollectionInfo info;
  std::size_t disks = 0, annuli = 0;
  // Stored models left out of ranking because their rows are damaged (docs/storage.md, Damage).
  std::int64_t damaged = 0;
  std::vector<DamagedModel> damaged_models;  // the named ones (a lost row has no name)
  TermWeights weights;                       // what its searches rank with now
};

struct ModelUpload {
  std::string id, label;
  std::string bytes;
  MeshFormat format = MeshFormat::unknown;
  std::optional<SharedPayload> payload = std::nullopt;  // ModelToStore::payload
  // False when the id was made from the upload (its file name or bytes), not asked for: a new
  // upload whose bytes a stored model has then answers with that model instead of a duplicate.
  bool id_given = true;
};

struct StoredModel {
  ModelSummary summary;
  std::vector<StoredChart> charts;       // as the index stores them
  std::optional<MeshAnalysis> analysis;  // none when `existing`
  bool existing = false;                 // the bytes were stored already: nothing was added
};

struct ModelPage {
  std::vector<ModelSummary> models;
  std::int64_t total = 0;
};

struct ModelView {
  ModelSummary summary;
  std::vector<StoredChart> charts;    // as stored, their samples as analysed
  std::optional<std::string> damage;  // why ranking leaves it out (no charts then)
};

// A stored model analysed again with its collection's settings: the charts the index holds.
struct ChartsView {
  ModelSummary summary;
  MeshAnalysis analysis;
};

struct SearchAnswer {
  MeshAnalysis analysis;
  ChartSet query;
  std::vector<RankedModel> ranked;
  std::shared_ptr<const CollectionSnapshot> collection;  // what `ranked` indexes into
  // What it was ranked with; none in partial mode, which ranks by the charts alone.
  std::optional<TermWeights> weights;
  double analysis_ms = 0, ranking_ms = 0;
  int ranking_threads = 1;  // its share of the budget (catalog/search_admission.h)
};

struct SimilarAnswer {
  std::shared_ptr<const CollectionSnapshot> collection;
  int query = 0;  // the stored model's position in `collection`
  std::vector<RankedModel> ranked;
  std::optional<TermWeights> weights;  // as SearchAnswer's
  double ranking_ms = 0;
  int ranking_threads = 1;
};

struct ReindexReport {
  CollectionInfo info;  // with the new settings
  std::size_t models = 0;
  std::size_t analyses = 0;  // more than models when models changed during the reindex
  std::vector<std::string> changed_settings;
  double seconds = 0;
};

// Called from the reindex's threads, under its lock: models analysed so far, models to analyse.
using ReindexProgress = std::function<void(std::size_t done, std::size_t total)>;

class Catalog {
 public:
  Catalog(ModelIndex& index, CatalogOptions options, MeshAnalyser analyser);

  // Set before serving; read by every call.
  CatalogOptions options;

  ModelIndex& index() { return index_; }
  const SearchAdmission& search_places() const { return searches_; }

  // ---- collections (catalog/collection_cases.cpp) ----
  // The defaults with `settings` applied ("invalid_setting" names a bad one).
  Result<CollectionInfo> create_collection(const std::string& name, const SettingTexts& settings);
  // The collection, created with `settings` if absent; "settings_differ" if it exists and a
  // setting given differs from its own (those change only by reindex).
  Result<CollectionInfo> open_or_create_collection(const std::string& name,
                                                   const SettingTexts& settings);
  Result<std::vector<CollectionInfo>> collections();
  Result<CollectionView> collection(const std::string& name);
  Result<bool> delete_collection(const std::string& name);
  // "collection_not_found" unless the collection exists (cheap: the published snapshot).
  std::optional<Error> check_collection(const std::string& name) const;

  // ---- models (catalog/model_cases.cpp) ----
  // Analysed with the collection's settings; "model_exists" unless replace. With a uid (an
  // import's, taken when it started), "collection_replaced" unless the collection of that name
  // is still the one of that uid, checked inside the write.
  Result<StoredModel> put_model(const std::string& collection, ModelUpload upload, bool replace,
                                const std::optional<std::string>& uid = std::nullopt);
  // The model (not damaged) that has the upload's bytes, if any; "model_exists" when the upload
  // asks for another label or payload than it has (answering with it would drop them).
  Result<std::optional<StoredModel>> model_with_bytes(const std::string& collection,
                                                      const ModelUpload& upload);
  // As put_model(replace), unless the stored model of that id has the same bytes: then nothing
  // is analysed and the answer is false.
  Result<bool> put_model_if_changed(const std::string& collection, ModelUpload upload);
  Result<ModelPage> models(const std::string& collection, std::int64_t offset, std::int64_t limit);
  Result<ModelView> model(const std::string& collection, const std::string& id);
  // The model's payload replaced (null: removed); "model_not_found".
  Result<ModelSummary> set_payload(const std::string& collection, const std::string& id,
                                   SharedPayload payload);
  Result<bool> delete_model(const std::string& collection, const std::string& id);
  Result<StoredMesh> mesh(const std::string& collection, const std::string& id);
  // PNG bytes, made when the model was analysed; "thumbnail_missing" for older models.
  Result<std::string> thumbnail(const std::string& collection, const std::string& id);
  Result<ChartsView> charts_view(const std::string& collection, const std::string& id);

  // ---- searches (catalog/search_cases.cpp) ----
  // The upload analysed and ranked with the collection's settings, against its charts of those
  // settings even when a reindex swaps them meanwhile.
  // The scope's page of the ranking (catalog/search_scope.h): its filters apply before the top k.
  // Each waits for a place among options.searches ("overloaded" when too many wait already).
  Result<SearchAnswer> search(const std::string& collection, std::string_view bytes,
                              MeshFormat format, const SearchScope& scope);
  Result<SimilarAnswer> similar(const std::string& collection, const std::string& id,
                                const SearchScope& scope);
  // Charts and signatures with the default settings; nothing stored.
  Result<MeshAnalysis> signatures(std::string_view bytes, MeshFormat format, double* ms);

  // ---- reindexing (catalog/reindex.cpp) ----
  // Every stored mesh analysed again with the collection's settings changed by `changes` (none:
  // the same settings, e.g. after a change of the signature code) while searches go on with the
  // old charts; then all swapped in one transaction. Any model failing its analysis leaves the
  // collection as it was ("reindex_failed"); one reindex of a collection at a time
  // ("reindex_running").
  Result<ReindexReport> reindex(const std::string& collection, const SettingTexts& changes,
                                const ReindexProgress& progress = {});

  // ---- aliases (catalog/alias_cases.cpp) ----
  // Reads, searches and model writes take an alias wherever they take a collection's name, and
  // act on the collection it points at when they start; creating, deleting and reindexing a
  // collection take its own name only.
  Result<AliasInfo> put_alias(const std::string& name, const std::string& collection);
  Result<bool> delete_alias(const std::string& name);
  std::map<std::string, std::string> aliases() const;        // alias -> collection
  Result<std::string> alias(const std::string& name) const;  // its collection, "alias_not_found"
  // The collection an alias points at now; any other name as it is.
  std::string resolved(const std::string& name) const;

  // ---- the index as a whole (catalog/catalog.cpp) ----
  Result<bool> write_copy(const std::string& path);

 private:
  // The distance options `c` ranks with in `mode`: its settings', with the rigid weight chosen
  // for it under ranking auto (catalog/term_weights.h); partial mode measures nothing (it ranks
  // by the charts alone) and has no weights.
  ModelDistanceOptions ranking_distance(const CollectionSnapshot& c, MatchMode mode,
                                        std::optional<TermWeights>& weights, int threads);
  // The collection as published now, or "collection_not_found".
  Result<std::shared_ptr<const CollectionSnapshot>> published(const std::string& name) const;
  Result<MeshAnalysis> analyse(std::string_view bytes, MeshFormat format,
                               const AnalysisOptions& options, double* ms = nullptr) const;

  ModelIndex& index_;
  MeshAnalyser analyser_;
  WriteGate write_gate_;  // closed by a reindex for its last catch-up
  std::mutex reindexing_mutex_;
  std::set<std::string> reindexing_;  // collections being reindexed
  TermWeightCache term_weights_;      // ranking auto's measured weights, by collection
  SearchAdmission searches_;          // the places of searches and similars
};

// The id of an upload given none: its file name's stem if that can name a model, else the
// start of its content hash.
std::string default_model_id(const std::string& filename, std::string_view bytes);

}  // namespace reebdex
