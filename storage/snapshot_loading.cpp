#include "storage/snapshot_loading.h"

#include <future>

#include "core/matching/model_distance.h"
#include "storage/alias_table.h"
#include "storage/chart_arena.h"
#include "storage/chart_companion.h"
#include "storage/collection_table.h"
#include "storage/index_generation.h"
#include "storage/model_check.h"
#include "storage/model_check_table.h"
#include "storage/model_rows.h"
#include "storage/model_table.h"
#include "storage/rigid_table.h"
#include "storage/spectrum_table.h"
#include "storage/stored_chart_set.h"

namespace reebdex {
namespace {

// Models read from SQLite at a time, while the previous ones are checked and built on another
// thread: reading is about half of a load, checking and building (logarithms, checksums, chart
// sets) the other half (docs/storage.md, Start).
constexpr std::size_t kModelsPerBatch = 2048;

// Each model's key, spectrum, rigid terms and checksum come from one statement over the
// collection, its charts from one lookup a model: three lookups a model before, the half of a
// load that reads.
constexpr const char* kSelectModels =
    "SELECT m.id, m.external_id, m.label, s.eigenvalues, k.checksum, p.payload, r.version, "
    "r.panorama, r.d2 FROM models m "
    "LEFT JOIN spectra s ON s.model_id = m.id LEFT JOIN model_checks k ON k.model_id = m.id "
    "LEFT JOIN payloads p ON p.model_id = m.id LEFT JOIN rigid_terms r ON r.model_id = m.id "
    "WHERE m.collection_id = ?1 ORDER BY m.external_id";

struct ReadModel {
  ModelKey key;
  ModelRows rows;
  std::optional<std::int64_t> checksum;
  std::optional<std::string> payload;  // its text as stored
};

// What a loaded model is: its chart set and payload, or why it is damaged.
struct BuiltModel {
  // Emplaced, never assigned: a vector assigned takes the memory of the one it replaces, so an
  // assignment would leave a placed set on the heap.
  std::optional<ChartSet> set;
  SharedPayload payload;
  std::optional<std::string> damage;
};

std::optional<std::string> damage_of(const CollectionRow& owner, const ModelKey& key,
                                     const ReadModel& model) {
  const ModelRows& rows = model.rows;
  if (rows.damage) return rows.damage;
  if (!model.checksum) return "its checksum is missing";
  if (*model.checksum != std::int64_t(model_checksum(owner.row, key.id, key.label, rows.charts,
                                                     rows.spectrum, rows.rigid)))
    return "its rows do not match their checksum";
  if (auto why = implausible_values(rows.charts)) return why;
  // Every model of a collection has as many eigenvalues as it keeps (none when it keeps 0): a
  // model with fewer would be ranked on a different scale, without a word.
  const std::size_t kept = std::size_t(owner.info.settings.analysis.spectrum.eigenvalues);
  if (rows.spectrum.size() != kept)
    return "it has " + std::to_string(rows.spectrum.size()) +
           " eigenvalues where the collection keeps " + std::to_string(kept);
  return std::nullopt;
}

BuiltModel build_model(const CollectionRow& owner, const ModelKey& key, const ReadModel& model,
                       ChartArena* arena) {
  BuiltModel built;
  built.damage = damage_of(owner, key, model);
  if (!built.damage && model.payload) {
    // Outside the checksum (a payload changes without the charts): checked for what it must be.
    Result<SharedPayload> payload = parse_payload(*model.payload);
    if (payload)
      built.payload = std::move(*payload);
    else
      built.damage = "its payload is not a JSON object of at most " +
                     std::to_string(kMaxPayloadBytes) + " bytes";
  }
  if (!built.damage)
    built.set.emplace(stored_chart_set(model.rows.charts, model.rows.spectrum, model.rows.rigid,
                                       sample_scale(owner.info.settings.distance.metric), arena));
  return built;
}

// The next models of `models` (at most kModelsPerBatch) into `batch`, whose models' storage is
// reused (a fresh batch each time made the kernel hand out and zero about 6 KB a model again
// and again: a fifth of the reading thread's time); `ended` once it has none left: stepping a
// finished statement again would start it over. Errors are the file's (SQLite cannot read it),
// which refuse the whole index.
Result<bool> read_batch(SqliteStatement& models, ChartReader& charts, bool& ended,
                        std::vector<ReadModel>& batch) {
  std::size_t n = 0;
  while (n < kModelsPerBatch) {
    Result<bool> row = models.step();
    if (!row) return row.error();
    if (!*row) {
      ended = true;
      break;
    }
    if (n == batch.size()) batch.emplace_back();
    ReadModel& m = batch[n];
    m.key = {models.column_int64(0), models.column_text(1), models.column_text(2)};
    Result<std::vector<double>> spectrum = decode_spectrum(
        models.column_is_null(3) ? std::nullopt
                                 : std::optional<std::string_view>(models.column_blob(3)),
        m.key.row);
    m.checksum.reset();
    if (!models.column_is_null(4)) m.checksum = models.column_int64(4);
    m.payload.reset();
    if (!models.column_is_null(5)) m.payload = models.column_text(5);
    std::optional<RigidTermsColumns> rigid;
    if (!models.column_is_null(6))
      rigid =
          RigidTermsColumns{models.column_int64(6), models.column_blob(7), models.column_blob(8)};
    Result<bool> rows = read_model_rows_into(charts, m.key.row, std::move(spectrum),
                                             decode_rigid_terms(rigid, m.key.row), m.rows);
    if (!rows) return rows.error();
    ++n;
  }
  batch.resize(n);
  return true;
}

using BuiltBatch = std::vector<std::pair<ModelKey, BuiltModel>>;

// Every model of the collection, in id order in batches, checked and built: batch n+1 is read
// into one buffer while batch n is built from the other.
Result<std::vector<BuiltBatch>> read_and_build(SqliteConnection& connection, ChartReader& charts,
                                               const CollectionRow& row, ChartArena* arena) {
  Result<SqliteStatement> models = connection.prepare(kSelectModels);
  if (!models) return models.error();
  models->bind_int64(1, row.row);
  std::vector<BuiltBatch> batches;
  std::vector<ReadModel> buffers[2];
  std::future<void> building;
  bool ended = false;
  for (int next = 0; !ended; next = 1 - next) {
    Result<bool> read = read_batch(*models, charts, ended, buffers[next]);
    if (building.valid()) building.get();
    if (!read) return read.error();
    if (buffers[next].empty()) break;
    batches.emplace_back(buffers[next].size());
    building =
        std::async(std::launch::async, [&row, &out = batches.back(), &read = buffers[next], arena] {
          for (std::size_t i = 0; i < read.size(); ++i) {
            BuiltModel built = build_model(row, read[i].key, read[i], arena);
            out[i] = {std::move(read[i].key), std::move(built)};
          }
        });
  }
  if (building.valid()) building.get();
  return batches;
}

// The collection of `row` with the models a load read (from SQLite or the companion), paged.
std::shared_ptr<const CollectionSnapshot> assembled(const CollectionRow& row, std::int64_t lost,
                                                    CompanionCollection models,
                                                    std::shared_ptr<ChartArena> arena) {
  auto collection = std::make_shared<CollectionSnapshot>();
  collection->name = row.info.name;
  collection->uid = row.info.uid;
  collection->settings = row.info.settings;
  collection->settings_generation = row.info.settings_generation;
  collection->lost_models = lost;
  collection->damaged = std::move(models.damaged);
  collection->models =
      ModelPages::from_sorted(std::move(models.ids), std::move(models.labels),
                              std::move(models.charts), std::move(models.payloads), arena);
  return collection;
}

Result<std::shared_ptr<const CollectionSnapshot>> load_collection(
    SqliteConnection& connection, ChartReader& chart_reader, const CollectionRow& row,
    std::int64_t lost, std::shared_ptr<ChartArena> arena) {
  Result<std::vector<BuiltBatch>> batches =
      read_and_build(connection, chart_reader, row, arena.get());
  if (!batches) return batches.error();
  std::size_t models = 0;
  for (const BuiltBatch& b : *batches) models += b.size();
  CompanionCollection read;
  read.ids.reserve(models);
  read.labels.reserve(models);
  read.charts.reserve(models);
  read.payloads.reserve(models);
  for (BuiltBatch& batch : *batches)
    for (auto& [key, model] : batch) {
      if (model.damage) {
        read.damaged.push_back({std::move(key.id), std::move(*model.damage)});
        continue;
      }
      read.ids.push_back(std::move(key.id));
      read.labels.push_back(std::move(key.label));
      read.charts.push_back(std::move(*model.set));
      read.payloads.push_back(std::move(model.payload));
    }
  return assembled(row, lost, std::move(read), std::move(arena));
}

// The collection of `row` from the companion's records.
Result<std::shared_ptr<const CollectionSnapshot>> companion_collection(
    const ChartCompanion& companion, const CollectionRow& row, std::int64_t lost,
    std::shared_ptr<ChartArena> arena) {
  std::pmr::memory_resource* resource = arena ? arena.get() : std::pmr::get_default_resource();
  Result<CompanionCollection> read =
      companion.collection(row.info.uid, row.info.settings_generation, row.info.models, resource);
  if (!read) return read.error();
  return assembled(row, lost, std::move(*read), std::move(arena));
}

}  // namespace

Result<std::shared_ptr<const IndexSnapshot>> load_snapshot(SqliteConnection& connection,
                                                           const std::string& charts_beside,
                                                           const ChartCompanion* companion) {
  Result<std::vector<CollectionRow>> rows = all_collections(connection);
  if (!rows) return rows.error();
  if (companion && companion->collection_count() != rows->size())
    return make_error("companion_stale", "it has " + std::to_string(companion->collection_count()) +
                                             " collections, the index " +
                                             std::to_string(rows->size()));
  Result<ChartReader> charts = ChartReader::prepare(connection);
  if (!charts) return charts.error();
  Result<std::map<std::int64_t, std::int64_t>> lost = lost_models(connection);
  if (!lost) return lost.error();
  auto snapshot = std::make_shared<IndexSnapshot>();
  for (const CollectionRow& row : *rows) {
    const auto lost_here = lost->find(row.row);
    const std::int64_t lost_count = lost_here == lost->end() ? 0 : lost_here->second;
    Result<std::shared_ptr<const CollectionSnapshot>> collection =
        companion
            ? companion_collection(*companion, row, lost_count, chart_arena_beside(charts_beside))
            : load_collection(connection, *charts, row, lost_count,
                              chart_arena_beside(charts_beside));
    if (!collection) return collection.error();
    snapshot->collections.push_back(std::move(*collection));
  }
  Result<std::map<std::string, std::string>> aliases = all_aliases(connection);
  if (!aliases) return aliases.error();
  snapshot->aliases = std::move(*aliases);
  return std::shared_ptr<const IndexSnapshot>(std::move(snapshot));
}

std::int64_t damaged_models(const IndexSnapshot& snapshot) {
  std::int64_t n = 0;
  for (const auto& c : snapshot.collections) n += c->damage_count();
  return n;
}

ModelDamage damage_of(const IndexSnapshot& snapshot) {
  ModelDamage damage;
  for (const auto& c : snapshot.collections) {
    for (const DamagedModel& d : c->damaged) damage[c->name + "/" + d.id] = 1;
    if (c->lost_models > 0) damage[c->name] = c->lost_models;
  }
  return damage;
}

Result<LoadedIndex> load_index(SqliteConnection& connection, const std::string& charts_beside,
                               const std::string& companion_path) {
  // The generation and the rows it names, in one read: a write between them would pair a
  // companion with rows it was not written from.
  Result<bool> begun = connection.execute("BEGIN");
  if (!begun) return begun.error();
  const auto ended = [&](auto result) {
    connection.execute(result ? "COMMIT" : "ROLLBACK");
    return result;
  };
  Result<std::int64_t> generation = index_generation(connection);
  if (!generation) return ended(Result<LoadedIndex>(generation.error()));
  LoadedIndex loaded;
  loaded.generation = *generation;
  if (!companion_path.empty()) {
    Result<ChartCompanion> companion = ChartCompanion::open(companion_path, *generation);
    Result<std::shared_ptr<const IndexSnapshot>> from_companion =
        companion ? load_snapshot(connection, charts_beside, &*companion)
                  : Result<std::shared_ptr<const IndexSnapshot>>(companion.error());
    if (from_companion) {
      loaded.snapshot = std::move(*from_companion);
      loaded.from_companion = true;
      return ended(Result<LoadedIndex>(std::move(loaded)));
    }
    // A companion that cannot be read is a cache that missed: the rows are the index.
    if (from_companion.error().code != "companion_stale" &&
        from_companion.error().code != "storage_corrupt")
      return ended(Result<LoadedIndex>(from_companion.error()));
    loaded.companion_refused = from_companion.error().message;
  }
  Result<std::shared_ptr<const IndexSnapshot>> from_rows = load_snapshot(connection, charts_beside);
  if (!from_rows) return ended(Result<LoadedIndex>(from_rows.error()));
  loaded.snapshot = std::move(*from_rows);
  return ended(Result<LoadedIndex>(std::move(loaded)));
}

}  // namespace reebdex
