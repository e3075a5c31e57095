// Parts cut out of whole meshes, for the partial benchmark (docs/matching.md, Partial
// similarity): the geodesic ball around a vertex (an extremity: a feature point), left open where
// it was cut, as a user's scan of a limb or a head would be.
#pragma once

#include <span>

#include "core/mesh/mesh.h"

namespace reebdex {

// The radii reebdex cut-parts cuts part k of a mesh at, as fractions of its geodesic diameter:
// kPartRadiusFractions[k % 3].
constexpr double kPartRadiusFractions[] = {0.2, 0.3, 0.4};

// The triangles whose three corners are within `radius` of `centre` by `distance` (geodesic
// distances from centre, one a vertex), the piece of them that holds centre (triangles joined by
// an edge), their vertices renumbered. Empty when no triangle qualifies.
TriangleMesh cut_part(const TriangleMesh& mesh, std::span<const double> distance, int centre,
                      double radius);

}  // namespace reebdex
