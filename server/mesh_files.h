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

// Files are taken as given; folders are walked recursively for .off, .obj, .ply and .stl files
// (any case). Sorted by id; missing paths are reported in `missing`.
std::vector<MeshFile> find_mesh_files(const std::vector<std::string>& paths,
                                      std::vector<std::string>& missing);

// A file's bytes; `io_error` when it cannot be opened.
Result<std::string> file_bytes(const std::string& path);

}  // namespace reebdex
