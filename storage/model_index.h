// The SQLite index (docs/storage.md): collections, models (with the uploaded mesh, compressed, so
// the index can be rebuilt) and their charts, behind one writer connection; and the in-memory
// snapshot that searches rank against, replaced atomically after every write. Knows nothing of
// HTTP.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/matching/chart_set.h"
#include "core/pipeline/collection_settings.h"
#include "core/pipeline/mesh_analysis.h"
#include "storage/index_opening.h"
#include "storage/model_pages.h"
#include "storage/stored_chart.h"
#include "storage/stored_rigid_terms.h"

namespace reebdex {

// A stored model that the snapshot leaves out because its rows are damaged (docs/storage.md,
// Damage): ranking never sees it until a write or a reindex stores it whole again.
struct DamagedModel {
  std::string id;
  std::string reason;  // "checksum mismatch", "chart 3: a sample that is not a finite ratio"
};

// One collection as searches see it, immutable once published.
struct CollectionSnapshot {
  std::string name;
  std::string uid;              // CollectionInfo::uid
  CollectionSettings settings;  // what every chart of it was made with, and queries must be
  std::int64_t settings_generation = 1;
  ModelPages models;  // in id order, their charts in the scale of settings' chart metric
  std::vector<DamagedModel> damaged;  // in id order, none of them in `models`
  std::int64_t lost_models = 0;       // models whose row itself is lost: no id to name
  std::int64_t damage_count() const { return std::int64_t(damaged.size()) + lost_models; }
};

// Every collection at one moment. Shared by readers; never modified after publication.
struct IndexSnapshot {
  std::vector<std::shared_ptr<const CollectionSnapshot>> collections;  // sorted by name
  std::map<std::string, std::string> aliases;  // alias -> collection (storage/alias_table.h)
  // The collection of exactly this name.
  std::shared_ptr<const CollectionSnapshot> find(const std::string& name) const;
  // The collection an alias points at; any other name as it is.
  const std::string& resolve(const std::string& name) const;
};

struct AliasInfo {
  std::string name, collection;
  bool created = false;  // false: an existing alias was repointed
};

struct CollectionInfo {
  std::string name;
  std::int64_t models = 0;
  std::string created_at;  // ISO 8601, UTC
  CollectionSettings settings;
  std::int64_t settings_generation = 1;  // bumped by every change of the settings
  // 32 hex digits given at creation, never to another collection (names and generations are
  // reused once a collection is deleted and another made with its name).
  std::string uid;
};

// The collection a write was prepared against (its mesh analysed, its charts rebuilt): checked
// inside the write's transaction, "collection_replaced" when the collection of that name is
// another one now, "settings_changed" when its settings changed since.
struct CollectionVersion {
  std::string uid;
  std::int64_t settings_generation = 1;
  bool operator==(const CollectionVersion&) const = default;
};
CollectionVersion version_of(const CollectionSnapshot& collection);

struct ModelSummary {
  std::string id, label;
  int vertices = 0, faces = 0, genus = 0, charts = 0;
  double surface_area = 0;
  std::string content_hash;  // hex SHA-256 of the uploaded bytes
  int signature_version = 0;
  std::string created_at;
  SharedPayload payload;  // storage/model_payload.h; null: none
  // Set by put_model, inside its transaction: whether a model of this id was replaced (so that
  // of concurrent first writes of one id exactly one is told it created it).
  bool replaced = false;
  // Set by put_model when asked `unless_content_stored` and a model of the collection has these
  // bytes: this is that model, and nothing was written.
  bool existing = false;
};

// What a write stores: the analysis of a mesh plus the bytes it came from.
struct ModelToStore {
  std::string id, label;
  std::string mesh_bytes;  // as uploaded
  MeshFormat format = MeshFormat::unknown;
  const MeshAnalysis* analysis = nullptr;
  // Unset: a replaced model keeps its payload (a new one has none); null: none.
  std::optional<SharedPayload> payload = std::nullopt;
  // A new model whose bytes a model of the collection has already is not written: the write
  // answers with that one (ModelSummary::existing), checked inside its transaction.
  bool unless_content_stored = false;
};

// A stored model's charts made again under new settings (replace_charts): what the index keeps
// of its analysis, small enough to hold for a whole collection.
struct RebuiltCharts {
  std::string id;
  std::string content_hash;  // of the stored mesh the analysis was made from
  int vertices = 0, faces = 0, genus = 0;
  double surface_area = 0;
  std::vector<StoredChart> charts;
  std::vector<double> spectrum;  // the eigenvalues, as stored; empty: none
  StoredRigidTerms rigid;        // the panoramic views and D2 histogram; empty: none
  std::string thumbnail_png;     // core/drawing/chart_thumbnail.h; empty if it could not be made
};
RebuiltCharts rebuilt_charts(std::string id, std::string content_hash,
                             const MeshAnalysis& analysis);
// A collection's rebuilt charts, by model id.
using RebuiltCollection = std::map<std::string, RebuiltCharts>;

struct ReplaceOutcome {
  bool replaced = false;
  // When not replaced: the models added, replaced or deleted since their charts were rebuilt
  // (their content hash differs, or no rebuilt charts were given for them); rebuild those first.
  std::vector<std::string> changed_ids;
  CollectionInfo info;  // when replaced: the collection with its new settings
};

struct StoredMesh {
  std::string bytes;  // decompressed, as uploaded
  MeshFormat format = MeshFormat::unknown;
  std::string label;
  std::string content_hash;  // hex SHA-256 of `bytes`, checked when it was read
};

// Error codes: "settings_changed" (a write analysed under settings a reindex has replaced),
// "collection_replaced" (a write prepared against a collection since deleted, whose name another
// collection has taken),
// "storage_error" (SQLite failed; message has its text), "storage_full" (no
// space left for a write), "storage_corrupt"
// (a chart BLOB of the wrong length, an unknown schema version), "collection_not_found",
// "collection_exists", "model_not_found", "model_exists", "invalid_name", "read_only" (a write
// to an index opened read-only).
class ModelIndex {
 public:
  // Opens (storage/index_opening.h: nothing is written before the file is accepted) or creates
  // the database (WAL, synchronous=FULL, foreign_keys=ON), migrates the schema forward (PRAGMA
  // user_version), and loads every signature into the first snapshot, leaving damaged models
  // out. Read-only: nothing written, no migration, every write "read_only".
  static Result<std::unique_ptr<ModelIndex>> open(const std::string& path,
                                                  const IndexOpenOptions& options = {});
  ~ModelIndex();
  ModelIndex(const ModelIndex&) = delete;
  ModelIndex& operator=(const ModelIndex&) = delete;

  // The current snapshot; cheap (an atomic shared_ptr load), safe from any thread.
  std::shared_ptr<const IndexSnapshot> snapshot() const;

  // Writes (serialised internally on the one writer connection). Each publishes a new snapshot.
  Result<CollectionInfo> create_collection(const std::string& name,
                                           const CollectionSettings& settings = {});
  Result<bool> delete_collection(const std::string& name);
  // A model and its charts in one transaction; "model_exists" unless replace is true. With the
  // collection's version when the mesh was analysed, "collection_replaced" or "settings_changed"
  // if the collection is no longer that one or its settings have changed since.
  Result<ModelSummary> put_model(const std::string& collection, const ModelToStore& model,
                                 bool replace,
                                 std::optional<CollectionVersion> prepared_against = std::nullopt);
  Result<bool> delete_model(const std::string& collection, const std::string& id);
  // The model's payload replaced (null: removed); its charts and checksum stay as they are.
  Result<ModelSummary> set_payload(const std::string& collection, const std::string& id,
                                   SharedPayload payload);
  // In one transaction: every model's charts replaced by `rebuilt`, the settings written and
  // the generation bumped; or nothing at all when a model changed since (see ReplaceOutcome).
  // "collection_replaced" or "settings_changed" if the collection is no longer at `version`.
  Result<ReplaceOutcome> replace_charts(const std::string& collection,
                                        const CollectionSettings& settings,
                                        const CollectionVersion& version,
                                        const RebuiltCollection& rebuilt);

  // Points an alias at a collection (made, or repointed: atomically for readers). Aliases and
  // collections share one namespace ("name_in_use"); a collection an alias points at cannot be
  // deleted ("collection_aliased"). Read them from snapshot()->aliases.
  Result<AliasInfo> put_alias(const std::string& name, const std::string& collection);
  Result<bool> delete_alias(const std::string& name);  // "alias_not_found"

  // Reads (from the writer connection, under its lock; they are rare and small).
  Result<std::vector<CollectionInfo>> collections();
  Result<CollectionInfo> collection(const std::string& name);
  Result<std::vector<ModelSummary>> models(const std::string& collection, std::int64_t offset,
                                           std::int64_t limit, std::int64_t* total);
  Result<ModelSummary> model(const std::string& collection, const std::string& id);
  // A model's charts as stored, in the shape's chart order.
  Result<std::vector<StoredChart>> charts(const std::string& collection, const std::string& id);
  Result<StoredMesh> mesh(const std::string& collection, const std::string& id);
  // The model's thumbnail (PNG bytes); "thumbnail_missing" for a model stored before thumbnails
  // were made (a reindex makes them).
  Result<std::string> thumbnail(const std::string& collection, const std::string& id);
  // The id of a model of the collection whose uploaded bytes have this hash (the first by id), if
  // any: an upload without an id is not stored twice.
  Result<std::optional<std::string>> model_with_content(const std::string& collection,
                                                        const std::string& content_hash);
  // The content hash of a stored model, if any (for skipping unchanged files).
  Result<std::optional<std::string>> content_hash(const std::string& collection,
                                                  const std::string& id);

  // A consistent copy of the whole database (VACUUM INTO), for backups and read replicas.
  Result<bool> write_copy(const std::string& path);

  // Opened read-only (asked, or the file cannot be written: then `unwritable` says why).
  bool read_only() const;
  const std::string& unwritable() const;
  // What the opening mended, "" for nothing: indexes out of step with their tables, rebuilt
  // from them (storage/table_index_agreement.h).
  const std::string& mended() const;
  // Whether the opening read the models from the charts companion (storage/chart_companion.h),
  // and if it tried and could not, why.
  bool loaded_from_companion() const;
  const std::string& companion_refused() const;
  // Writes the charts companion from the current snapshot (what serve does once it is ready),
  // unless the opening read a current one and nothing was written since: the bytes written, 0
  // for nothing to write (that, or an index in memory or read-only). "companion_stale" when
  // another process wrote the file since the load (the snapshot is not its rows), "cancelled"
  // once `stop` is set, "io_error" when the file cannot be written.
  Result<std::size_t> write_companion(const std::atomic<bool>& stop);
  // Whether the companion is stale (writes since it was read or written) and nothing has changed
  // the index, nor a try at writing it failed, for `quiet`: when serve writes it again.
  bool companion_due(std::chrono::seconds quiet) const;

 private:
  ModelIndex() = default;
  struct State;
  std::unique_ptr<State> state_;
};

// Hex SHA-256 of bytes (content hashes).
std::string sha256_hex(std::string_view bytes);

}  // namespace reebdex
