#include "api/model_json.h"

#include <algorithm>
#include <vector>

#include "api/settings_json.h"
#include "api/signature_json.h"
#include "core/matching/spectral_distance.h"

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
          {"created_at", m.created_at}};
}

nlohmann::json chart_set_to_json(const ChartSet& charts) {
  std::vector<std::pair<const ChartDescriptor*, const char*>> all;
  for (const ChartDescriptor& c : charts.disks) all.emplace_back(&c, "disk");
  for (const ChartDescriptor& c : charts.annuli) all.emplace_back(&c, "annulus");
  std::sort(all.begin(), all.end(),
            [](const auto& a, const auto& b) { return a.first->chart_id < b.first->chart_id; });
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [c, type] : all)
    out.push_back({{"id", c->chart_id},
                   {"type", type},
                   {"area_ratio", c->area_ratio},
                   {"f_span_ratio", c->f_span_ratio},
                   {"signature", c->signature}});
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
    // The parts of the distance; no spectral part for a model analysed without a spectrum.
    const bool has_spectrum = r.spectral != kNoSpectralDistance;
    results.push_back({{"id", collection.ids[r.index]},
                       {"label", collection.labels[r.index]},
                       {"distance", r.distance},
                       {"rcu", r.rcu},
                       {"spectral", has_spectrum ? nlohmann::json(r.spectral) : nlohmann::json()},
                       {"matches", matches}});
  }
  return results;
}

}  // namespace reebdex
