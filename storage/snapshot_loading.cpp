#include "storage/snapshot_loading.h"

#include "storage/chart_table.h"
#include "storage/collection_table.h"
#include "storage/model_check.h"
#include "storage/model_check_table.h"
#include "storage/model_table.h"
#include "storage/spectrum_table.h"
#include "storage/stored_chart.h"

namespace reebdex {
namespace {

struct SnapshotReaders {
  ChartReader charts;
  SpectrumReader spectra;
  ModelCheckReader checks;
};

// A model's rows as stored, whole: the reason it is damaged, or none. Errors are the file's
// (SQLite cannot read it), which refuse the whole index.
Result<std::optional<std::string>> read_model(SnapshotReaders& readers, const CollectionRow& owner,
                                              const ModelKey& key, ChartSet& set) {
  Result<std::vector<StoredChart>> stored = readers.charts.charts_of(key.row);
  Result<std::vector<double>> spectrum = readers.spectra.spectrum_of(key.row);
  for (const Error* e :
       {stored ? nullptr : &stored.error(), spectrum ? nullptr : &spectrum.error()})
    if (e) {
      if (e->code != "model_damaged") return *e;
      return std::optional<std::string>(e->message);
    }
  Result<std::optional<std::int64_t>> checksum = readers.checks.checksum_of(key.row);
  if (!checksum) return checksum.error();
  if (!*checksum) return std::optional<std::string>("its checksum is missing");
  if (**checksum != std::int64_t(model_checksum(owner.row, key.id, key.label, *stored, *spectrum)))
    return std::optional<std::string>("its rows do not match their checksum");
  if (auto why = implausible_values(*stored)) return why;
  // Every model of a collection has as many eigenvalues as it keeps (none when it keeps 0): a
  // model with fewer would be ranked on a different scale, without a word.
  const std::size_t kept = std::size_t(owner.info.settings.analysis.spectrum.eigenvalues);
  if (spectrum->size() != kept)
    return std::optional<std::string>("it has " + std::to_string(spectrum->size()) +
                                      " eigenvalues where the collection keeps " +
                                      std::to_string(kept));
  set = chart_set_from_stored(*stored, *spectrum);
  return std::optional<std::string>();
}

Result<std::shared_ptr<const CollectionSnapshot>> load_collection(SqliteConnection& connection,
                                                                  SnapshotReaders& readers,
                                                                  const CollectionRow& row,
                                                                  std::int64_t lost) {
  Result<std::vector<ModelKey>> keys = model_keys(connection, row.row);
  if (!keys) return keys.error();
  auto collection = std::make_shared<CollectionSnapshot>();
  collection->name = row.info.name;
  collection->settings = row.info.settings;
  collection->settings_generation = row.info.settings_generation;
  collection->lost_models = lost;
  collection->ids.reserve(keys->size());
  collection->labels.reserve(keys->size());
  collection->charts.reserve(keys->size());
  for (ModelKey& key : *keys) {
    ChartSet set;
    Result<std::optional<std::string>> damage = read_model(readers, row, key, set);
    if (!damage) return damage.error();
    if (*damage) {
      collection->damaged.push_back({std::move(key.id), std::move(**damage)});
      continue;
    }
    collection->ids.push_back(std::move(key.id));
    collection->labels.push_back(std::move(key.label));
    collection->charts.push_back(std::move(set));
  }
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
  return std::shared_ptr<const IndexSnapshot>(std::move(snapshot));
}

std::int64_t damaged_models(const IndexSnapshot& snapshot) {
  std::int64_t n = 0;
  for (const auto& c : snapshot.collections) n += c->damage_count();
  return n;
}

}  // namespace reebdex
