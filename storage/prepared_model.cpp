#include "storage/prepared_model.h"

#include "core/drawing/chart_thumbnail.h"
#include "storage/mesh_compression.h"
#include "storage/model_check.h"
#include "storage/name_validation.h"
#include "storage/utc_timestamp.h"

namespace reebdex {

Result<PreparedModel> prepare_model(const ModelToStore& model) {
  // A new model's id and label are held to the stricter rules inside its write, once it is known
  // that no model of that id is there.
  if (auto error = check_existing_name(model.id, "model id")) return *error;
  if (auto error = check_existing_label(model.label)) return *error;
  if (model.analysis == nullptr)
    return make_error("storage_error", "model " + model.id + " has no analysis to store");
  Result<std::string> compressed = compress_mesh(model.mesh_bytes);
  if (!compressed) return compressed.error();

  // What the analysis gives is what a reindex stores too.
  RebuiltCharts analysed = rebuilt_charts(model.id, sha256_hex(model.mesh_bytes), *model.analysis);
  // What a load would leave out as damaged is never written (core gives no such values).
  if (auto why = implausible_values(analysed.charts))
    return make_error("storage_error", "model " + model.id + ": the analysis gave " + *why);
  PreparedModel prepared;
  ModelSummary& s = prepared.row.summary;
  s.id = model.id;
  s.label = model.label;
  s.vertices = analysed.vertices;
  s.faces = analysed.faces;
  s.genus = analysed.genus;
  s.charts = static_cast<int>(analysed.charts.size());
  s.surface_area = analysed.surface_area;
  s.content_hash = std::move(analysed.content_hash);
  s.signature_version = kSignatureVersion;
  s.created_at = iso8601_utc_now();
  prepared.row.mesh_format = mesh_format_name(model.format);
  prepared.row.mesh_size = static_cast<std::int64_t>(model.mesh_bytes.size());
  prepared.row.compressed_mesh = std::move(*compressed);
  prepared.charts = std::move(analysed.charts);
  prepared.spectrum = std::move(analysed.spectrum);
  prepared.rigid = std::move(analysed.rigid);
  prepared.thumbnail_png = std::move(analysed.thumbnail_png);
  prepared.payload = model.payload;
  prepared.unless_content_stored = model.unless_content_stored;
  return prepared;
}

RebuiltCharts rebuilt_charts(std::string id, std::string content_hash,
                             const MeshAnalysis& analysis) {
  RebuiltCharts rebuilt;
  rebuilt.id = std::move(id);
  rebuilt.content_hash = std::move(content_hash);
  rebuilt.vertices = analysis.clean.mesh.vertex_count();
  rebuilt.faces = analysis.clean.mesh.triangle_count();
  rebuilt.genus = analysis.signature.genus;
  rebuilt.surface_area = analysis.signature.surface_area;
  rebuilt.charts = stored_charts(analysis.signature);
  rebuilt.spectrum = analysis.spectrum;
  rebuilt.rigid = stored_rigid_terms(analysis);
  // A thumbnail that cannot be made leaves the model without one, not unstored.
  if (Result<std::string> png = chart_thumbnail_png(analysis.clean.mesh, analysis.signature))
    rebuilt.thumbnail_png = std::move(*png);
  return rebuilt;
}

}  // namespace reebdex
