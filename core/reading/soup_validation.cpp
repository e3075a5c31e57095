#include "core/reading/soup_validation.h"

#include <cstdio>
#include <string>

namespace reebdex {
namespace {

std::string format_position(Vec3 p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%g, %g, %g)", p.x, p.y, p.z);
  return text;
}

}  // namespace

std::optional<Error> validate_soup(const PolygonSoup& soup, std::size_t max_vertices) {
  const std::size_t n = soup.positions.size();
  if (n > max_vertices)
    return make_error("mesh_too_many_vertices", "the mesh has " + std::to_string(n) +
                                                    " vertices, more than the cap of " +
                                                    std::to_string(max_vertices));
  for (std::size_t v = 0; v < n; ++v) {
    Vec3 p = soup.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return make_error(
          "mesh_coordinates_not_finite",
          "vertex " + std::to_string(v) + " has a non-finite coordinate " + format_position(p));
  }
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (std::int64_t index : soup.faces[f])
      if (index < 0 || static_cast<std::uint64_t>(index) >= n)
        return make_error("mesh_index_out_of_range",
                          "face " + std::to_string(f) + " refers to vertex " +
                              std::to_string(index) + " but the mesh has " + std::to_string(n) +
                              " vertices");
  return std::nullopt;
}

}  // namespace reebdex
