#include "storage/snapshot_loading.h"

#include <future>

#include "core/matching/model_distance.h"
#include "storage/alias_table.h"
#include "storage/collection_table.h"
#include "storage/model_check.h"
#include "storage/model_check_table.h"
#include "storage/model_rows.h"
#include "storage/model_table.h"

namespace reebdex {
namespace {

// Models read from SQLite at a time, while the previous ones are checked and built on another
// thread: reading is about half of a load, checking and building (logarithms, checksums, chart
// sets) the other half (docs/storage.md, Start).
constexpr std::size_t kModelsPerBatch = 2048;

struct SnapshotReaders {
  ChartReader charts;
  SpectrumReader spectra;
  ModelCheckReader checks;
};

struct ReadModel {
  ModelRows rows;
  std::optional<std::int64_t> checksum;
};

// What a loaded model is: its chart set, or why it is damaged.
struct BuiltModel {
  ChartSet set;
  std::optional<std::string> damage;
};

std::optional<std::string> damage_of(const CollectionRow& owner, const ModelKey& key,
                                     const ReadModel& model) {
  const ModelRows& rows = model.rows;
  if (rows.damage) return rows.damage;
  if (!model.checksum) return "its checksum is missing";
  if (*model.checksum !=
      std::int64_t(model_checksum(owner.row, key.id, key.label, rows.charts, rows.spectrum)))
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

BuiltModel build_model(const CollectionRow& owner, const ModelKey& key, const ReadModel& model) {
  BuiltModel built;
  built.damage = damage_of(owner, key, model);
  if (!built.damage)
    built.set = chart_set_from_stored(model.rows.charts, model.rows.spectrum,
                                      sample_scale(owner.info.settings.distance.metric));
  return built;
}

// Errors are the file's (SQLite cannot read it), which refuse the whole index.
Result<std::vector<ReadModel>> read_batch(SnapshotReaders& readers,
                                          std::span<const ModelKey> keys) {
  std::vector<ReadModel> out(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    Result<ModelRows> rows = read_model_rows(readers.charts, readers.spectra, keys[i].row);
    if (!rows) return rows.error();
    Result<std::optional<std::int64_t>> checksum = readers.checks.checksum_of(keys[i].row);
    if (!checksum) return checksum.error();
    out[i] = {std::move(*rows), *checksum};
  }
  return out;
}

// Every model of the collection built, in key order: batch n+1 is read while batch n is built.
Result<std::vector<BuiltModel>> read_and_build(SnapshotReaders& readers, const CollectionRow& row,
                                               const std::vector<ModelKey>& keys) {
  std::vector<BuiltModel> built(keys.size());
  std::future<void> building;
  const std::span<const ModelKey> all(keys);
  for (std::size_t begin = 0; begin < keys.size(); begin += kModelsPerBatch) {
    const std::size_t count = std::min(kModelsPerBatch, keys.size() - begin);
    Result<std::vector<ReadModel>> batch = read_batch(readers, all.subspan(begin, count));
    if (building.valid()) building.get();
    if (!batch) return batch.error();
    building = std::async(std::launch::async, [&, begin, read = std::move(*batch)] {
      for (std::size_t i = 0; i < read.size(); ++i)
        built[begin + i] = build_model(row, keys[begin + i], read[i]);
    });
  }
  if (building.valid()) building.get();
  return built;
}

Result<std::shared_ptr<const CollectionSnapshot>> load_collection(SqliteConnection& connection,
                                                                  SnapshotReaders& readers,
                                                                  const CollectionRow& row,
                                                                  std::int64_t lost) {
  Result<std::vector<ModelKey>> keys = model_keys(connection, row.row);
  if (!keys) return keys.error();
  Result<std::vector<BuiltModel>> built = read_and_build(readers, row, *keys);
  if (!built) return built.error();
  auto collection = std::make_shared<CollectionSnapshot>();
  collection->name = row.info.name;
  collection->settings = row.info.settings;
  collection->settings_generation = row.info.settings_generation;
  collection->lost_models = lost;
  std::vector<std::string> ids, labels;
  std::vector<ChartSet> charts;
  ids.reserve(keys->size());
  labels.reserve(keys->size());
  charts.reserve(keys->size());
  for (std::size_t i = 0; i < keys->size(); ++i) {
    ModelKey& key = (*keys)[i];
    if ((*built)[i].damage) {
      collection->damaged.push_back({std::move(key.id), std::move(*(*built)[i].damage)});
      continue;
    }
    ids.push_back(std::move(key.id));
    labels.push_back(std::move(key.label));
    charts.push_back(std::move((*built)[i].set));
  }
  collection->models =
      ModelPages::from_sorted(std::move(ids), std::move(labels), std::move(charts));
  return std::shared_ptr<const CollectionSnapshot>(std::move(collection));
}

}  // namespace

Result<std::shared_ptr<const IndexSnapshot>> load_snapshot(SqliteConnection& connection) {
  Result<std::vector<CollectionRow>> rows = all_collections(connection);
  if (!rows) return rows.error();
  Result<ChartReader> charts = ChartReader::prepare(connection);
  if (!charts) return charts.error();
  Result<SpectrumReader> spectra = SpectrumReader::prepare(connection);
  if (!spectra) return spectra.error();
  Result<ModelCheckReader> checks = ModelCheckReader::prepare(connection);
  if (!checks) return checks.error();
  Result<std::map<std::int64_t, std::int64_t>> lost = lost_models(connection);
  if (!lost) return lost.error();
  SnapshotReaders readers{std::move(*charts), std::move(*spectra), std::move(*checks)};
  auto snapshot = std::make_shared<IndexSnapshot>();
  for (const CollectionRow& row : *rows) {
    const auto lost_here = lost->find(row.row);
    Result<std::shared_ptr<const CollectionSnapshot>> collection =
        load_collection(connection, readers, row, lost_here == lost->end() ? 0 : lost_here->second);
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

}  // namespace reebdex
