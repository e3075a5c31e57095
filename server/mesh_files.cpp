#include "server/mesh_files.h"

#include <algorithm>
#include <filesystem>

#include "core/reading/mesh_format.h"
#include "core/reading/mesh_reader.h"

namespace reebdex {

std::vector<MeshFile> find_mesh_files(const std::vector<std::string>& paths,
                                      std::vector<std::string>& missing) {
  namespace fs = std::filesystem;
  std::vector<MeshFile> files;
  for (const std::string& given : paths) {
    std::error_code error;
    if (fs::is_directory(given, error)) {
      for (auto it = fs::recursive_directory_iterator(given, error);
           !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
        if (!it->is_regular_file(error)) continue;
        const fs::path& p = it->path();
        if (mesh_format_from_name(p.filename().string()) == MeshFormat::unknown) continue;
        files.push_back({p.string(), fs::relative(p, given, error).generic_string()});
      }
    } else if (fs::is_regular_file(given, error)) {
      files.push_back({given, fs::path(given).filename().string()});
    } else {
      missing.push_back(given);
    }
  }
  std::sort(files.begin(), files.end(),
            [](const MeshFile& a, const MeshFile& b) { return a.id < b.id; });
  return files;
}

Result<std::string> file_bytes(const std::string& path) {
  return read_mesh_file_bytes(path);
}

}  // namespace reebdex
