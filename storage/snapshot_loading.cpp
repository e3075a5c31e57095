#include "storage/snapshot_loading.h"

#include "storage/chart_table.h"
#include "storage/collection_table.h"
#include "storage/model_table.h"
#include "storage/spectrum_table.h"
#include "storage/stored_chart.h"

namespace reebdex {
namespace {

Result<std::shared_ptr<const CollectionSnapshot>> load_collection(SqliteConnection& connection,
                                                                  ChartReader& charts,
                                                                  SpectrumReader& spectra,
                                                                  const CollectionRow& row) {
  Result<std::vector<ModelKey>> keys = model_keys(connection, row.row);
  if (!keys) return keys.error();
  auto collection = std::make_shared<CollectionSnapshot>();
  collection->name = row.info.name;
  collection->settings = row.info.settings;
  collection->settings_generation = row.info.settings_generation;
  collection->ids.reserve(keys->size());
  collection->labels.reserve(keys->size());
  collection->charts.reserve(keys->size());
  for (ModelKey& key : *keys) {
    Result<std::vector<StoredChart>> stored = charts.charts_of(key.row);
    if (!stored) return stored.error();
    Result<std::vector<double>> spectrum = spectra.spectrum_of(key.row);
    if (!spectrum) return spectrum.error();
    // Every model of a collection has as many eigenvalues as it keeps (none when it keeps 0): a
    // model with fewer would be ranked on a different scale, without a word.
    const std::size_t kept = std::size_t(row.info.settings.analysis.spectrum.eigenvalues);
    if (spectrum->size() != kept)
      return make_error("storage_corrupt", "model " + key.id + " of collection " + row.info.name +
                                               " has " + std::to_string(spectrum->size()) +
                                               " eigenvalues where the collection keeps " +
                                               std::to_string(kept));
    collection->ids.push_back(std::move(key.id));
    collection->labels.push_back(std::move(key.label));
    collection->charts.push_back(chart_set_from_stored(*stored, *spectrum));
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
  auto snapshot = std::make_shared<IndexSnapshot>();
  for (const CollectionRow& row : *rows) {
    Result<std::shared_ptr<const CollectionSnapshot>> collection =
        load_collection(connection, *charts, *spectra, row);
    if (!collection) return collection.error();
    snapshot->collections.push_back(std::move(*collection));
  }
  return std::shared_ptr<const IndexSnapshot>(std::move(snapshot));
}

}  // namespace reebdex
