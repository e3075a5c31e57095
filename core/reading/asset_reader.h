// Reading glTF/GLB (with Draco), Collada and FBX through Assimp and 3MF through lib3mf,
// contained: the library runs in the reader process (reebdex-reader, started fresh for each read,
// with limited memory and CPU time and no file system, network or new process: reader_process.h),
// so that a crash, a hang, an allocation without end or an out-of-bounds read on hostile bytes is
// an error value here and never touches the daemon's memory. Only triangles are kept (strips and
// fans triangulated, node transforms applied); points and lines are left out and reported in
// PolygonSoup::reading_repairs
// ("ignored_points_and_lines").
//
// Before the child: a glTF or GLB is checked (gltf_preflight.h), a Collada file's references
// (collada_references.h); the child's memory limit is relative to the input
// (reader_memory_limit.h).
//
// Error codes: those of read_mesh, and "mesh_no_faces" (only points and lines),
// "mesh_buffer_missing" (a .gltf whose buffers are separate files), "mesh_external_reference"
// (another file or address named), "mesh_expansion_limit" (more geometry placed or allocated
// than the file's size allows), "mesh_reader_crashed", "mesh_reader_limit", "analysis_timeout",
// "analysis_cancelled", "reader_missing" (the reader executable is not installed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/mesh/mesh.h"
#include "core/reading/mesh_reader.h"

namespace reebdex {

// `format` must be an asset format (is_asset_format). A .gltf must be self-contained (its
// buffers data: URIs, see gltf_buffers.h).
Result<PolygonSoup> read_asset(std::string_view bytes, MeshFormat format,
                               const ReadOptions& options);

// The reader process's side (reader/main.cpp): parses `bytes` in THIS process (import_asset) and
// encodes the answer that read_asset decodes. Never called in the daemon.
std::string asset_answer(std::string_view bytes, MeshFormat format, std::uint64_t max_vertices,
                         std::uint64_t max_faces);

// What read_asset makes of an answer to a read of `input_bytes`: the counts checked against
// `options`' caps, the input's placed-geometry bound (placed_geometry_bound.h) and the answer's
// length before anything is allocated (also for the tests that run the reader directly).
Result<PolygonSoup> decode_asset_answer(std::string_view answer, const ReadOptions& options,
                                        std::size_t input_bytes);

}  // namespace reebdex
