// The analysed mesh as a browser draws it: the cleaned (and possibly refined) mesh that the
// charts refer to, which is not the uploaded one (cleaning merges, drops and reorders), with the
// chart of every triangle and the type of every chart.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/pipeline/mesh_analysis.h"

namespace reebdex {

// {"positions": [x0, y0, z0, x1, ...], "triangles": [a0, b0, c0, ...], "face_charts": [chart of
//  each triangle], "chart_types": ["disk" | "annulus", ... by chart id]}; positions as floats.
nlohmann::json geometry_to_json(const MeshAnalysis& analysis);

// Sets out["geometry"], or refuses with "geometry_too_large" when the mesh has more triangles
// than `max_triangles` (about 50 bytes of JSON each).
std::optional<Error> add_geometry(nlohmann::json& out, const MeshAnalysis& analysis,
                                  std::size_t max_triangles);

}  // namespace reebdex
