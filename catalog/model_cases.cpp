// The model use cases: store (analysed with the collection's settings), list, read, delete, the
// stored mesh, and the stored mesh analysed again for drawing.
#include <algorithm>

#include "catalog/catalog.h"
#include "storage/not_found_errors.h"

namespace reebdex {
namespace {

// A write analysed under settings that a reindex replaced before it committed is analysed again
// with the new ones; more than this many reindexes during one write is not worth waiting out.
constexpr int kWriteAttempts = 3;

}  // namespace

Result<StoredModel> Catalog::put_model(const std::string& name, ModelUpload upload, bool replace,
                                       const std::optional<std::string>& uid) {
  const std::string collection = resolved(name);  // an alias reads its collection
  if (!replace && !upload.id_given) {  // these bytes stored already? (checked again in the write)
    Result<std::optional<StoredModel>> same = model_with_bytes(collection, upload);
    if (!same) return same.error();
    if (*same) return std::move(**same);
  }
  const WriteGate::Passage passage(write_gate_);
  for (int attempt = 0;; ++attempt) {
    const auto found = published(collection);
    if (!found) return found.error();
    const CollectionSnapshot& snapshot = **found;
    // Prepared against this collection, or the one of that uid, refused at once if it has gone
    // (an import's meshes are not analysed for nothing) and in the write if it goes meanwhile.
    if (uid && *uid != snapshot.uid) return collection_replaced(collection);
    const CollectionVersion version = version_of(snapshot);
    Result<MeshAnalysis> analysis =
        analyse(upload.bytes, upload.format, snapshot.settings.analysis);
    if (!analysis) return analysis.error();
    const ModelToStore model{upload.id,
                             upload.label,
                             upload.bytes,
                             upload.format,
                             &*analysis,
                             upload.payload,
                             !replace && !upload.id_given};
    Result<ModelSummary> summary = index_.put_model(collection, model, replace, version);
    if (summary && summary->existing) {  // another upload of these bytes got there first
      Result<std::optional<StoredModel>> same = model_with_bytes(collection, upload);
      if (!same) return same.error();
      if (*same) return std::move(**same);
    }
    if (summary) {
      std::vector<StoredChart> charts = stored_charts(analysis->signature);  // what was written
      return StoredModel{std::move(*summary), std::move(charts), std::move(*analysis), false};
    }
    if (summary.error().code != "settings_changed" || attempt + 1 == kWriteAttempts)
      return summary.error();
  }
}

Result<std::optional<StoredModel>> Catalog::model_with_bytes(const std::string& collection,
                                                             const ModelUpload& upload) {
  Result<std::optional<std::string>> same =
      index_.model_with_content(collection, sha256_hex(upload.bytes));
  if (!same) return same.error();
  if (!*same) return std::optional<StoredModel>();
  Result<ModelView> view = model(collection, **same);
  if (!view) return view.error();
  if (view->damage) return std::optional<StoredModel>();  // stored anew: the upload can mend it
  // An answer with the stored model must not drop what the upload asked for silently.
  const bool other_label = !upload.label.empty() && upload.label != view->summary.label;
  const SharedPayload& stored = view->summary.payload;
  const bool other_payload =
      upload.payload &&
      (*upload.payload ? !stored || (*upload.payload)->json != stored->json : bool(stored));
  if (other_label || other_payload)
    return make_error("model_exists", "model " + **same + " of " + collection +
                                          " has these bytes already, with another label or "
                                          "payload: PUT it, or PATCH its payload, to change them");
  return std::optional<StoredModel>(
      StoredModel{std::move(view->summary), std::move(view->charts), std::nullopt, true});
}

Result<bool> Catalog::put_model_if_changed(const std::string& name, ModelUpload upload) {
  const std::string collection = resolved(name);  // an alias reads its collection
  Result<std::optional<std::string>> stored = index_.content_hash(collection, upload.id);
  if (!stored) return stored.error();
  if (stored->has_value() && **stored == sha256_hex(upload.bytes)) return false;
  Result<StoredModel> put = put_model(collection, std::move(upload), true);
  if (!put) return put.error();
  return true;
}

Result<ModelPage> Catalog::models(const std::string& name, std::int64_t offset,
                                  std::int64_t limit) {
  const std::string collection = resolved(name);  // an alias reads its collection
  ModelPage page;
  Result<std::vector<ModelSummary>> models = index_.models(collection, offset, limit, &page.total);
  if (!models) return models.error();
  page.models = std::move(*models);
  return page;
}

Result<ModelView> Catalog::model(const std::string& name, const std::string& id) {
  const std::string collection = resolved(name);  // an alias reads its collection
  Result<ModelSummary> summary = index_.model(collection, id);
  if (!summary) return summary.error();
  ModelView view{std::move(*summary), {}, std::nullopt};
  // The charts of a model ranking holds; a damaged one (left out of ranking) shows why instead,
  // and its rows are not read: they may not be readable.
  const auto c = index_.snapshot()->find(collection);
  if (c && !c->models.position_of(id)) {
    for (const DamagedModel& d : c->damaged)
      if (d.id == id) view.damage = d.reason;
    if (view.damage) return view;
  }
  // Read after the summary: a delete in between is a model_not_found, as it would be before.
  Result<std::vector<StoredChart>> charts = index_.charts(collection, id);
  if (!charts) return charts.error();
  view.charts = std::move(*charts);
  return view;
}

Result<ModelSummary> Catalog::set_payload(const std::string& name, const std::string& id,
                                          SharedPayload payload) {
  return index_.set_payload(resolved(name), id,
                            std::move(payload));  // an alias reads its collection
}

Result<bool> Catalog::delete_model(const std::string& name, const std::string& id) {
  const std::string collection = resolved(name);  // an alias reads its collection
  return index_.delete_model(collection, id);
}

Result<StoredMesh> Catalog::mesh(const std::string& name, const std::string& id) {
  const std::string collection = resolved(name);  // an alias reads its collection
  return index_.mesh(collection, id);
}

Result<std::string> Catalog::thumbnail(const std::string& name, const std::string& id) {
  return index_.thumbnail(resolved(name), id);  // an alias reads its collection
}

Result<ChartsView> Catalog::charts_view(const std::string& name, const std::string& id) {
  const std::string collection = resolved(name);  // an alias reads its collection
  const auto found = published(collection);
  if (!found) return found.error();
  Result<ModelSummary> summary = index_.model(collection, id);
  if (!summary) return summary.error();
  Result<StoredMesh> mesh = index_.mesh(collection, id);
  if (!mesh) return mesh.error();
  Result<MeshAnalysis> analysis = analyse(mesh->bytes, mesh->format, (*found)->settings.analysis);
  if (!analysis) return analysis.error();
  return ChartsView{std::move(*summary), std::move(*analysis)};
}

}  // namespace reebdex
