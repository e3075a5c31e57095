#include "core/reading/placed_geometry_bound.h"

#include <algorithm>
#include <string>

namespace reebdex {
namespace {

Error over(std::uint64_t placed, std::uint64_t bound, const char* what, std::size_t bytes) {
  return make_error("mesh_expansion_limit",
                    "the scene places " + std::to_string(placed) + " " + what + ", more than the " +
                        std::to_string(bound) + " a file of " + std::to_string(bytes) +
                        " bytes may place (its meshes are instanced many times): send the "
                        "instances merged into one mesh, or fewer of them");
}

}  // namespace

std::uint64_t placed_vertex_bound(std::size_t input_bytes) {
  return std::max(kMinPlacedVertices, kPlacedVerticesPerInputByte * std::uint64_t(input_bytes));
}

std::uint64_t placed_triangle_bound(std::size_t input_bytes) {
  return std::max(kMinPlacedTriangles, kPlacedTrianglesPerInputByte * std::uint64_t(input_bytes));
}

std::optional<Error> check_placed_geometry(std::uint64_t vertices, std::uint64_t triangles,
                                           std::size_t input_bytes) {
  const std::uint64_t vertex_bound = placed_vertex_bound(input_bytes);
  const std::uint64_t triangle_bound = placed_triangle_bound(input_bytes);
  if (vertices > vertex_bound) return over(vertices, vertex_bound, "vertices", input_bytes);
  if (triangles > triangle_bound) return over(triangles, triangle_bound, "triangles", input_bytes);
  return std::nullopt;
}

}  // namespace reebdex
