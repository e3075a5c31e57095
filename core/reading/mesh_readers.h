// Internal to the mesh readers: one parser per format (each in its own file) and the errors they
// share. read_mesh dispatches here and validates coordinates and indices afterwards.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/mesh/mesh.h"
#include "core/reading/mesh_reader.h"

namespace reebdex {

Result<PolygonSoup> read_off(std::string_view bytes, const ReadOptions& options);
Result<PolygonSoup> read_obj(std::string_view bytes, const ReadOptions& options);
Result<PolygonSoup> read_ply(std::string_view bytes, const ReadOptions& options);
Result<PolygonSoup> read_stl(std::string_view bytes, const ReadOptions& options);

// OFF header keywords: [ST][C][N][4][n]OFF.
bool is_off_keyword(std::string_view token);

inline Error parse_error(int line, const std::string& what) {
  return make_error("mesh_parse_error", "line " + std::to_string(line) + ": " + what);
}

inline Error truncated_error(const std::string& what) {
  return make_error("mesh_truncated", "the file ends early: " + what);
}

inline Error empty_error(const std::string& what) {
  return make_error("mesh_empty", what);
}

inline Error too_many_vertices_error(std::uint64_t count, std::size_t cap) {
  return make_error("mesh_too_many_vertices", "the mesh has " + std::to_string(count) +
                                                  " vertices, more than the cap of " +
                                                  std::to_string(cap));
}

inline Error too_many_faces_error(std::uint64_t count, std::size_t cap) {
  return make_error("mesh_too_many_faces", "the mesh has " + std::to_string(count) +
                                               " faces, more than the cap of " +
                                               std::to_string(cap));
}

// Whether `remaining` bytes can hold `count` records of at least `min_bytes` each; guards every
// reserve() against headers that announce more than the file holds. Overflow-safe.
inline bool can_hold(std::size_t remaining, std::uint64_t count, std::uint64_t min_bytes) {
  return min_bytes == 0 || count <= remaining / min_bytes;
}

}  // namespace reebdex
