// The checks every PolygonSoup passes before it is used, whoever produced it: a vertex cap, finite
// coordinates and face indices within range. Shared by read_mesh and clean_mesh so that both
// report a defect with the same code and message.
#pragma once

#include <cstddef>
#include <optional>

#include "core/base/result.h"
#include "core/mesh/mesh.h"

namespace reebdex {

// "mesh_too_many_vertices", "mesh_coordinates_not_finite" or "mesh_index_out_of_range", naming the
// first offending vertex or face; nullopt if the soup is sound.
std::optional<Error> validate_soup(const PolygonSoup& soup, std::size_t max_vertices);

}  // namespace reebdex
