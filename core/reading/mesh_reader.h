// Reading OFF, OBJ, PLY and STL files (ASCII and binary) into a PolygonSoup, with exact per-defect
// errors and caps checked before anything is allocated; glTF/GLB, 3MF, Collada and FBX through
// Assimp in a child process (asset_reader.h). Thread-safe: no global state.
//
// Error codes: "mesh_empty", "mesh_format_unknown", "mesh_parse_error" (with the line),
// "mesh_truncated", "mesh_too_many_vertices", "mesh_too_many_faces",
// "mesh_coordinates_not_finite", "mesh_index_out_of_range", "io_error", "out_of_memory"; for the
// asset formats also "mesh_no_faces", "mesh_buffer_missing", "mesh_external_reference",
// "mesh_expansion_limit", "mesh_reader_crashed", "mesh_reader_limit" (asset_reader.h).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/base/analysis_deadline.h"
#include "core/base/result.h"
#include "core/mesh/mesh.h"
#include "core/reading/mesh_format.h"

namespace reebdex {

struct ReadOptions {
  std::size_t max_vertices = 2'000'000;
  std::size_t max_faces = 8'000'000;
  // Checked every few thousand vertices and faces (reading 64 MiB takes most of a second);
  // when reached, the read fails with its error. Not owned.
  const AnalysisDeadline* deadline = nullptr;
};

// Parses bytes in the given format; MeshFormat::unknown means "recognise it from the content".
// On success every coordinate is finite and every face index is in range.
Result<PolygonSoup> read_mesh(std::string_view bytes, MeshFormat format,
                              const ReadOptions& options = {});

// A file's bytes as reebdex stores them: as on disk, except that a .gltf's buffer files (named
// by relative uris) are embedded, so that the bytes alone read again (gltf_buffers.h).
// "io_error", "mesh_buffer_missing", "mesh_parse_error" (a .gltf that is not JSON),
// "mesh_expansion_limit" (a buffer file named twice).
Result<std::string> read_mesh_file_bytes(const std::string& path);

// Reads a file (read_mesh_file_bytes), the format given by its extension or, if that is
// unknown, by its content.
Result<PolygonSoup> read_mesh_file(const std::string& path, const ReadOptions& options = {});

}  // namespace reebdex
