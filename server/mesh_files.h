// Finding mesh files under the paths given on a command line.
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

struct MeshFile {
  std::string path;  // as found on disk
  // The model id: the path relative to the folder given with ':' between its folders
  // ("sub:cat0.off"), or the file name.
  std::string id;
};

// A path given, or an entry met in a folder, that could not be looked at: `io_error`, its
// message the OS reason ("Permission denied", "File name too long", "broken symbolic link").
struct UnreadableEntry {
  std::string path;
  Error error;
};

struct MeshFileSearch {
  std::vector<MeshFile> files;              // sorted by id
  std::vector<UnreadableEntry> unreadable;  // sorted by path
};

// Files are taken as given; folders are walked recursively for .off, .obj, .ply, .stl, .gltf,
// .glb, .3mf, .dae and .fbx files (any case; a .gltf's .bin buffers are not meshes). Links to
// files are followed, links to folders are not. The walk never stops early: a path that is
// missing, a folder that cannot be opened or listed, an entry whose type cannot be read, and a
// mesh-named entry that is a broken link or not a regular file (a FIFO, a device) are each an
// UnreadableEntry, and the walk goes on with the next entry. Entries whose names are not meshes'
// are not looked at.
MeshFileSearch find_mesh_files(const std::vector<std::string>& paths);

// A file's bytes as they are stored (read_mesh_file_bytes: a .gltf's buffer files embedded);
// `io_error` when it cannot be opened.
Result<std::string> file_bytes(const std::string& path);

}  // namespace reebdex
