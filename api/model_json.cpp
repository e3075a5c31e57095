#include "api/model_json.h"

#include <algorithm>
#include <vector>

#include "api/settings_json.h"
#include "api/signature_json.h"
#include "core/matching/rigid_distance.h"
#include "core/matching/spectral_distance.h"
#include "core/matching/term_agreement.h"

namespace reebdex {

nlohmann::json collection_to_json(const CollectionInfo& info) {
  return {{"name", info.name},
          {"models", info.models},
          {"created_at", info.created_at},
          {"settings", settings_to_json(info.settings)}};
}

nlohmann::json model_summary_to_json(const ModelSummary& m) {
  return {{"id", m.id},
          {"label", m.label},
          {"vertices", m.vertices},
          {"faces", m.faces},
          {"genus", m.genus},
          {"chart_count", m.charts},
          {"surface_area", m.surface_area},
          {"content_hash", m.content_hash},
          {"signature_version", m.signature_version},
          {"created_at", m.created_at},
          {"payload", payload_to_json(m.payload)}};
}

nlohmann::json payload_to_json(const SharedPayload& payload) {
  // Stored as nlohmann::json::dump() wrote it: it parses.
  return payload ? nlohmann::json::parse(payload->json) : nlohmann::json::object();
}

nlohmann::json stored_charts_to_json(const std::vector<StoredChart>& charts, bool signatures) {
  std::vector<const StoredChart*> all;
  for (const StoredChart& c : charts) all.push_back(&c);
  std::sort(all.begin(), all.end(),
            [](const StoredChart* a, const StoredChart* b) { return a->chart_id < b->chart_id; });
  nlohmann::json out = nlohmann::json::array();
  for (const StoredChart* c : all) {
    // As analysis_to_json shows an analysis's charts, from what the index keeps of them.
    nlohmann::json perimeters = nlohmann::json::array();
    if (c->perimeter_short) perimeters.push_back(*c->perimeter_short);
    if (c->perimeter_long) perimeters.push_back(*c->perimeter_long);
    const bool disk = c->type == ChartType::disk;
    out.push_back({{"id", c->chart_id},
                   {"type", disk ? "disk" : "annulus"},
                   {"arc", c->chart_id},
                   // The arc's Reeb graph nodes, which partial search's matching reads (charts
                   // sharing a node touch); null for a model stored before they were.
                   {"nodes", c->lower_node && c->upper_node
                                 ? nlohmann::json::array({*c->lower_node, *c->upper_node})
                                 : nlohmann::json()},
                   {"area_ratio", c->area_ratio},
                   {"f_span_ratio", c->f_span_ratio},
                   {"boundary_perimeters", perimeters},
                   {"face_count", c->face_count},
                   {"euler_characteristic", disk ? 1 : 0}});
    if (signatures) out.back()["signature"] = c->samples;
  }
  return out;
}

nlohmann::json query_to_json(const MeshAnalysis& analysis, const ChartSet& charts) {
  return {{"vertices", analysis.clean.mesh.vertex_count()},
          {"faces", analysis.clean.mesh.triangle_count()},
          {"genus", analysis.signature.genus},
          {"surface_area", analysis.signature.surface_area},
          {"charts", charts.size()},
          {"disks", charts.disks.size()},
          {"annuli", charts.annuli.size()},
          {"repairs", repairs_to_json(analysis.clean.repairs)}};
}

nlohmann::json ranked_to_json(std::span<const RankedModel> ranked,
                              const CollectionSnapshot& collection) {
  nlohmann::json results = nlohmann::json::array();
  for (const RankedModel& r : ranked) {
    nlohmann::json matches = nlohmann::json::array();
    for (const ChartMatch& m : r.matches)
      matches.push_back({{"query_chart", m.query_chart},
                         {"model_chart", m.model_chart},
                         {"distance", m.distance}});
    // The parts of the distance; no spectral (rigid) part for a model analysed without a
    // spectrum (stored before the rigid term).
    const bool has_spectrum = r.spectral != kNoSpectralDistance;
    const bool has_rigid = r.rigid != kNoRigidDistance;
    results.push_back(
        {{"id", collection.models.id(std::size_t(r.index))},
         {"label", collection.models.label(std::size_t(r.index))},
         {"payload", payload_to_json(collection.models.payload(std::size_t(r.index)))},
         {"distance", r.distance},
         {"rcu", r.rcu},
         {"spectral", has_spectrum ? nlohmann::json(r.spectral) : nlohmann::json()},
         {"rigid", has_rigid ? nlohmann::json(r.rigid) : nlohmann::json()},
         {"matches", matches}});
  }
  return results;
}

nlohmann::json term_weights_to_json(const TermWeights& weights) {
  nlohmann::json agreement;  // null: the weights are the collection's settings
  if (weights.agreement)
    agreement = {{"intrinsic", weights.agreement->intrinsic},
                 {"extrinsic", weights.agreement->extrinsic},
                 {"models", weights.agreement->models},
                 // Below it, the agreement is not measured and counts as even.
                 {"minimum", kAgreementMinimum}};
  return {{"rigid_weight", weights.rigid_weight},
          {"spectral_weight", weights.spectral_weight},
          {"agreement", agreement},
          {"measured_at_models",
           weights.agreement ? nlohmann::json(weights.measured_at_models) : nlohmann::json()}};
}

nlohmann::json term_weights_to_json(const std::optional<TermWeights>& weights) {
  return weights ? term_weights_to_json(*weights) : nlohmann::json();
}

}  // namespace reebdex
