// JSON forms of the index's records and of ranked results, as the HTTP API returns them.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "catalog/term_weights.h"
#include "core/matching/chart_set.h"
#include "core/matching/ranking.h"
#include "core/pipeline/mesh_analysis.h"
#include "storage/model_index.h"

namespace reebdex {

// {"name", "models", "created_at", "settings": {...}}
nlohmann::json collection_to_json(const CollectionInfo& info);
// {"id", "label", "vertices", "faces", "genus", "chart_count", "surface_area", "content_hash",
//  "signature_version", "created_at"}
nlohmann::json model_summary_to_json(const ModelSummary& model);
// The payload object; {} for none.
nlohmann::json payload_to_json(const SharedPayload& payload);
// A model's charts as stored, in chart id order, with the fields analysis_to_json gives a chart
// ("signature", the 64 samples, only when `signatures`: they are most of a model's answer).
nlohmann::json stored_charts_to_json(const std::vector<StoredChart>& charts, bool signatures);
// What a search says of its query mesh: {"vertices", "faces", "genus", "surface_area", "charts",
// "disks", "annuli", "repairs"}.
nlohmann::json query_to_json(const MeshAnalysis& analysis, const ChartSet& charts);
// {"results": [{"id", "label", "distance", "rcu", "spectral", "rigid", "matches":
//  [{"query_chart", "model_chart", "distance"}]}]}'s array (spectral, rigid: null for a model
//  without that term).
nlohmann::json ranked_to_json(std::span<const RankedModel> ranked,
                              const CollectionSnapshot& collection);
// {"rigid_weight", "spectral_weight", "agreement": {"intrinsic", "extrinsic", "models",
//  "minimum"} or null,
//  "measured_at_models": n or null}: what a collection ranks with (null: not ranking auto).
nlohmann::json term_weights_to_json(const TermWeights& weights);
// The same, null for none (a partial search's, ranked by the charts alone).
nlohmann::json term_weights_to_json(const std::optional<TermWeights>& weights);

}  // namespace reebdex
