// JSON form of a mesh analysis, as printed by `reebdex signature --json` and returned by the API.
#pragma once

#include <nlohmann/json.hpp>

#include "core/base/result.h"
#include "core/pipeline/mesh_analysis.h"

namespace reebdex {

nlohmann::json analysis_to_json(const MeshAnalysis& analysis);
nlohmann::json error_to_json(const Error& error);
// [{"kind", "count", "message"}] for each repair cleaning made.
nlohmann::json repairs_to_json(const std::vector<Repair>& repairs);
// Each stage's time in milliseconds, and the total (analysis_to_json's "timings_ms").
nlohmann::json timings_to_json(const MeshAnalysis& analysis);

}  // namespace reebdex
