#include "storage/index_writes.h"

#include "core/matching/model_distance.h"
#include "storage/chart_table.h"
#include "storage/collection_table.h"
#include "storage/model_check.h"
#include "storage/model_check_table.h"
#include "storage/model_table.h"
#include "storage/name_validation.h"
#include "storage/not_found_errors.h"
#include "storage/payload_table.h"
#include "storage/rigid_table.h"
#include "storage/settings_table.h"
#include "storage/snapshot_edits.h"
#include "storage/spectrum_table.h"
#include "storage/stored_chart_set.h"
#include "storage/thumbnail_table.h"
#include "storage/utc_timestamp.h"

namespace reebdex {
namespace {

// The collection as published; an empty one if the snapshot lacks it (it cannot, since every
// write that adds a row publishes it, but a missing entry must not take the daemon down).
std::shared_ptr<const CollectionSnapshot> published_collection(const IndexSnapshot& current,
                                                               const std::string& name) {
  if (auto collection = current.find(name)) return collection;
  auto empty = std::make_shared<CollectionSnapshot>();
  empty->name = name;
  return empty;
}

// Writes the model's row and charts; returns its created_at (the first write's, on replace), and
// sets `payload` to the one it has now (given, or kept from the model replaced).
Result<std::string> write_model_rows(SqliteConnection& connection, std::int64_t collection_row,
                                     const std::optional<FoundModel>& existing,
                                     const PreparedModel& model, SharedPayload& payload) {
  std::int64_t model_row = 0;
  if (existing) {
    model_row = existing->row;
    Result<bool> updated = update_model(connection, model_row, model.row);
    if (!updated) return updated.error();
    Result<bool> deleted = delete_charts(connection, model_row);
    if (!deleted) return deleted.error();
  } else {
    Result<std::int64_t> inserted = insert_model(connection, collection_row, model.row);
    if (!inserted) return inserted.error();
    model_row = *inserted;
  }
  Result<bool> charts = insert_charts(connection, model_row, model.charts);
  if (!charts) return charts.error();
  Result<bool> spectrum = write_spectrum(connection, model_row, model.spectrum);
  if (spectrum) spectrum = write_rigid_terms(connection, model_row, model.rigid);
  if (spectrum) spectrum = write_thumbnail(connection, model_row, model.thumbnail_png);
  if (spectrum && model.payload) spectrum = write_payload(connection, model_row, *model.payload);
  if (!spectrum) return spectrum.error();
  payload = model.payload ? *model.payload : existing ? existing->summary.payload : nullptr;
  Result<bool> check = write_model_check(
      connection, model_row, collection_row,
      model_checksum(collection_row, model.row.summary.id, model.row.summary.label, model.charts,
                     model.spectrum, model.rigid));
  if (!check) return check.error();
  return existing ? existing->summary.created_at : model.row.summary.created_at;
}

// Whether the collection is still the one a write was prepared against: same identity (its
// name may have passed to another collection since), same settings.
std::optional<Error> prepared_elsewhere(const CollectionRow& owner,
                                        const CollectionVersion& version) {
  const std::string& name = owner.info.name;
  if (owner.info.uid != version.uid) return collection_replaced(name);
  if (owner.info.settings_generation != version.settings_generation)
    return make_error("settings_changed", "the settings of collection " + name +
                                              " changed while the mesh was analysed");
  return std::nullopt;
}

}  // namespace

Result<WriteOutcome<CollectionInfo>> insert_collection_write(SqliteConnection& connection,
                                                             const IndexSnapshot& current,
                                                             const std::string& name,
                                                             const CollectionSettings& settings) {
  Result<std::optional<CollectionRow>> found =
      find_collection(connection, name, ModelCount::skipped);
  if (!found) return found.error();
  if (*found) return make_error("collection_exists", "a collection named " + name + " exists");
  if (current.aliases.count(name))
    return make_error("name_in_use", name + " is an alias: a collection cannot take its name");
  Result<CollectionRow> inserted = insert_collection(connection, name, iso8601_utc_now(), settings);
  if (!inserted) return inserted.error();
  auto empty = std::make_shared<CollectionSnapshot>();
  empty->name = name;
  empty->uid = inserted->info.uid;
  empty->settings = settings;
  return WriteOutcome<CollectionInfo>{std::move(inserted->info),
                                      index_with_collection(current, empty)};
}

Result<WriteOutcome<bool>> delete_collection_write(SqliteConnection& connection,
                                                   const IndexSnapshot& current,
                                                   const std::string& name) {
  Result<CollectionRow> collection = existing_collection(connection, name, ModelCount::skipped);
  if (!collection) return collection.error();
  for (const auto& [alias, target] : current.aliases)
    if (target == name)
      return make_error("collection_aliased", "the alias " + alias + " points at collection " +
                                                  name + ": point it elsewhere or delete it first");
  Result<bool> deleted = delete_collection_row(connection, collection->row);
  // Check rows of its lost models too: a collection made later may get the same row id.
  if (deleted) deleted = forget_collection_checks(connection, collection->row);
  if (!deleted) return deleted.error();
  return WriteOutcome<bool>{true, index_without_collection(current, name)};
}

Result<WriteOutcome<ModelSummary>> put_model_write(SqliteConnection& connection,
                                                   const IndexSnapshot& current,
                                                   const std::string& collection,
                                                   PreparedModel& model, bool replace) {
  Result<CollectionRow> owner = existing_collection(connection, collection, ModelCount::skipped);
  if (!owner) return owner.error();
  if (model.prepared_against)
    if (auto refused = prepared_elsewhere(*owner, *model.prepared_against)) return *refused;
  const std::string& id = model.row.summary.id;
  Result<std::optional<FoundModel>> existing = find_model(connection, owner->row, id);
  if (!existing) return existing.error();
  if (*existing && !replace)
    return make_error("model_exists", "collection " + collection + " already has a model " + id);
  if (model.unless_content_stored) {  // in the transaction: two such uploads at once add one
    Result<std::optional<std::string>> same =
        find_model_with_content(connection, owner->row, model.row.summary.content_hash);
    if (!same) return same.error();
    if (*same) {
      Result<std::optional<FoundModel>> stored = find_model(connection, owner->row, **same);
      if (!stored) return stored.error();
      if (*stored) {
        ModelSummary summary = (*stored)->summary;
        summary.existing = true;
        return WriteOutcome<ModelSummary>{std::move(summary),
                                          std::make_shared<IndexSnapshot>(current)};
      }
    }
  }
  // Only what a replaced model already has may follow the older rule (storage/name_validation.h):
  // its id, and its label if it keeps it.
  if (!*existing)
    if (auto error = check_name(id, "model id")) return *error;
  if (!*existing || (*existing)->summary.label != model.row.summary.label)
    if (auto error = check_label(model.row.summary.label)) return *error;
  SharedPayload payload;
  Result<std::string> created_at =
      write_model_rows(connection, owner->row, *existing, model, payload);
  if (!created_at) return created_at.error();

  ModelSummary summary = model.row.summary;
  summary.created_at = std::move(*created_at);
  summary.replaced = existing->has_value();
  summary.payload = payload;
  const CollectionSnapshot& before = *published_collection(current, collection);
  auto changed =
      collection_with_model(before, id, summary.label,
                            stored_chart_set(model.charts, model.spectrum, model.rigid,
                                             sample_scale(before.settings.distance.metric)),
                            std::move(payload));
  return WriteOutcome<ModelSummary>{std::move(summary), index_with_collection(current, changed)};
}

namespace {

// The models whose rebuilt charts are missing or were made from other bytes than those stored.
std::vector<std::string> changed_models(const std::vector<ModelContent>& stored,
                                        const RebuiltCollection& rebuilt) {
  std::vector<std::string> changed;
  for (const ModelContent& m : stored) {
    const auto it = rebuilt.find(m.id);
    if (it == rebuilt.end() || it->second.content_hash != m.content_hash) changed.push_back(m.id);
  }
  return changed;
}

}  // namespace

Result<WriteOutcome<ReplaceOutcome>> replace_charts_write(
    SqliteConnection& connection, const IndexSnapshot& current, const std::string& collection,
    const CollectionSettings& settings, const CollectionVersion& version,
    const RebuiltCollection& rebuilt, std::shared_ptr<ChartArena> arena) {
  Result<CollectionRow> owner = existing_collection(connection, collection);
  if (!owner) return owner.error();
  if (auto refused = prepared_elsewhere(*owner, version)) return *refused;
  const std::int64_t generation = version.settings_generation;
  Result<std::vector<ModelContent>> stored = model_contents(connection, owner->row);
  if (!stored) return stored.error();
  ReplaceOutcome outcome;
  outcome.changed_ids = changed_models(*stored, rebuilt);
  // Nothing written yet: the caller rebuilds the changed models and tries again.
  if (!outcome.changed_ids.empty())
    return WriteOutcome<ReplaceOutcome>{std::move(outcome),
                                        std::make_shared<IndexSnapshot>(current)};

  // Made afresh from the stored models (in id order, as a load gives): damaged ones come back
  // whole, rebuilt from their meshes.
  auto changed = std::make_shared<CollectionSnapshot>();
  changed->name = collection;
  changed->uid = owner->info.uid;
  changed->lost_models = published_collection(current, collection)->lost_models;  // no mesh left
  std::vector<std::string> ids, labels;
  std::vector<ChartSet> charts;
  std::vector<SharedPayload> payloads;
  for (const ModelContent& m : *stored) {
    const RebuiltCharts& r = rebuilt.at(m.id);
    Result<bool> done = update_model_analysis(connection, m.row, r);
    if (done) done = delete_charts(connection, m.row);
    if (done) done = insert_charts(connection, m.row, r.charts);
    if (done) done = write_spectrum(connection, m.row, r.spectrum);
    if (done) done = write_rigid_terms(connection, m.row, r.rigid);
    if (done) done = write_thumbnail(connection, m.row, r.thumbnail_png);
    // Rewritten as read: a payload row that does not parse (read as none) is mended to none.
    if (done) done = write_payload(connection, m.row, m.payload);
    if (done)
      done = write_model_check(
          connection, m.row, owner->row,
          model_checksum(owner->row, m.id, m.label, r.charts, r.spectrum, r.rigid));
    if (!done) return done.error();
    ids.push_back(m.id);
    labels.push_back(m.label);
    charts.push_back(stored_chart_set(r.charts, r.spectrum, r.rigid,
                                      sample_scale(settings.distance.metric), arena.get()));
    payloads.push_back(m.payload);
  }
  changed->models = ModelPages::from_sorted(std::move(ids), std::move(labels), std::move(charts),
                                            std::move(payloads), arena);
  if (Result<bool> done = write_settings(connection, owner->row, settings); !done)
    return done.error();
  if (Result<bool> done = write_settings_generation(connection, owner->row, generation + 1); !done)
    return done.error();
  changed->settings = settings;
  changed->settings_generation = generation + 1;
  outcome.replaced = true;
  outcome.info = owner->info;
  outcome.info.settings = settings;
  outcome.info.settings_generation = generation + 1;
  return WriteOutcome<ReplaceOutcome>{std::move(outcome), index_with_collection(current, changed)};
}

Result<WriteOutcome<bool>> delete_model_write(SqliteConnection& connection,
                                              const IndexSnapshot& current,
                                              const std::string& collection,
                                              const std::string& id) {
  Result<CollectionRow> owner = existing_collection(connection, collection, ModelCount::skipped);
  if (!owner) return owner.error();
  Result<std::optional<FoundModel>> existing = find_model(connection, owner->row, id);
  if (!existing) return existing.error();
  if (!*existing) return model_not_found(collection, id);
  Result<bool> deleted = delete_model_row(connection, (*existing)->row);
  if (!deleted) return deleted.error();
  auto changed = collection_without_model(*published_collection(current, collection), id);
  return WriteOutcome<bool>{true, index_with_collection(current, changed)};
}

Result<WriteOutcome<ModelSummary>> set_payload_write(SqliteConnection& connection,
                                                     const IndexSnapshot& current,
                                                     const std::string& collection,
                                                     const std::string& id,
                                                     const SharedPayload& payload) {
  Result<CollectionRow> owner = existing_collection(connection, collection, ModelCount::skipped);
  if (!owner) return owner.error();
  Result<std::optional<FoundModel>> existing = find_model(connection, owner->row, id);
  if (!existing) return existing.error();
  if (!*existing) return model_not_found(collection, id);
  Result<bool> written = write_payload(connection, (*existing)->row, payload);
  if (!written) return written.error();
  ModelSummary summary = (*existing)->summary;
  summary.payload = payload;
  // A damaged model (not in the snapshot) gets its payload stored; ranking still leaves it out.
  const CollectionSnapshot& before = *published_collection(current, collection);
  const std::optional<std::size_t> at = before.models.position_of(id);
  if (!at)
    return WriteOutcome<ModelSummary>{std::move(summary), std::make_shared<IndexSnapshot>(current)};
  auto changed = collection_with_model(before, id, before.models.label(*at),
                                       before.models.charts(*at), payload);
  return WriteOutcome<ModelSummary>{std::move(summary), index_with_collection(current, changed)};
}

}  // namespace reebdex
