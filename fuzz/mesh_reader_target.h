// The body shared by the per-format reader targets: bytes through read_mesh in one format, then
// read_mesh's promises (core/reading/mesh_reader.h) checked on whatever it returns.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/reading/mesh_reader.h"
#include "fuzz/fuzz_contract.h"

namespace reebdex {

inline void check_read_soup(const PolygonSoup& soup, const ReadOptions& options) {
  fuzz_require(!soup.positions.empty(), "a mesh read without error has vertices");
  fuzz_require(soup.positions.size() <= options.max_vertices, "the vertex cap holds");
  fuzz_require(soup.faces.size() <= options.max_faces, "the face cap holds");
  for (const Vec3& p : soup.positions)
    fuzz_require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                 "every coordinate read is finite");
  const auto n = static_cast<std::int64_t>(soup.positions.size());
  for (const auto& face : soup.faces)
    for (std::int64_t index : face)
      fuzz_require(index >= 0 && index < n, "every face index read is in range");
}

inline void check_read_error(const Error& error) {
  fuzz_require(is_one_of(error.code,
                         {"mesh_empty", "mesh_format_unknown", "mesh_parse_error", "mesh_truncated",
                          "mesh_too_many_vertices", "mesh_too_many_faces",
                          "mesh_coordinates_not_finite", "mesh_index_out_of_range", "out_of_memory",
                          // the asset formats' (asset_reader.h)
                          "mesh_no_faces", "mesh_buffer_missing", "mesh_reader_crashed",
                          "mesh_reader_limit", "mesh_external_reference", "mesh_expansion_limit"}),
               "read_mesh fails only with its documented codes");
  fuzz_require(!error.message.empty(), "every error has a message");
}

inline int fuzz_mesh_reader(const std::uint8_t* data, std::size_t size, MeshFormat format) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // Caps well above what -max_len can hold, so that they are reached only by counts that lie.
  ReadOptions options;
  options.max_vertices = 100'000;
  options.max_faces = 200'000;
  const Result<PolygonSoup> soup = read_mesh(bytes, format, options);
  if (soup)
    check_read_soup(*soup, options);
  else
    check_read_error(soup.error());
  return 0;
}

}  // namespace reebdex
