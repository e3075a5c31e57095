// Finding mesh files under the paths given on a command line.
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

struct MeshFile {
  std::string path;  // as found on disk
  std::string id;    // the model id: the path relative to the folder given, or the file name
};

// Files are taken as given; folders are walked recursively for .off, .obj, .ply, .stl, .gltf,
// .glb, .3mf, .dae and .fbx files (any case; a .gltf's .bin buffers are not meshes). Sorted by id;
// missing paths are reported in `missing`.
std::vector<MeshFile> find_mesh_files(const std::vector<std::string>& paths,
                                      std::vector<std::string>& missing);

// A file's bytes as they are stored (read_mesh_file_bytes: a .gltf's buffer files embedded);
// `io_error` when it cannot be opened.
Result<std::string> file_bytes(const std::string& path);

}  // namespace reebdex
