#include "server/mesh_files.h"

#include <algorithm>
#include <filesystem>

#include "core/reading/mesh_format.h"
#include "core/reading/mesh_reader.h"

namespace reebdex {
namespace {

namespace fs = std::filesystem;

// A model id is one URL path segment (storage/name_validation.h): the folders of a file's
// relative path are joined with ':' rather than '/'.
std::string model_id_of(const fs::path& relative) {
  std::string id;
  for (const fs::path& part : relative) {
    if (!id.empty()) id += ':';
    id += part.string();
  }
  return id;
}

bool has_mesh_name(const fs::path& path) {
  return mesh_format_from_name(path.filename().string()) != MeshFormat::unknown;
}

// One find_mesh_files: every folder opened by hand (rather than by a recursive_directory_iterator,
// which ends at the first folder it cannot open), so that what fails is noted and passed over.
class MeshFolderWalk {
 public:
  MeshFileSearch found;

  void unreadable(const fs::path& path, const std::string& reason) {
    found.unreadable.push_back({path.string(), make_error("io_error", reason)});
  }

  // `id_folder`: the folder's path relative to the folder given on the command line.
  void walk(const fs::path& folder, const fs::path& id_folder) {
    std::error_code error;
    fs::directory_iterator it(folder, error);
    if (error) return unreadable(folder, "cannot open the folder: " + error.message());
    for (; !error && it != fs::directory_iterator(); it.increment(error))
      visit(*it, id_folder / it->path().filename());
    if (error) unreadable(folder, "cannot list the whole folder: " + error.message());
  }

 private:
  void visit(const fs::directory_entry& entry, const fs::path& id) {
    std::error_code error;
    const fs::file_status own = entry.symlink_status(error);
    if (error) return unreadable(entry.path(), "cannot read its type: " + error.message());
    if (fs::is_directory(own)) return walk(entry.path(), id);
    if (!has_mesh_name(entry.path())) return;
    const fs::file_status target = fs::is_symlink(own) ? entry.status(error) : own;
    if (error && target.type() == fs::file_type::not_found)
      return unreadable(entry.path(), "broken symbolic link");
    if (error) return unreadable(entry.path(), "cannot follow the link: " + error.message());
    if (fs::is_regular_file(target))
      found.files.push_back({entry.path().string(), model_id_of(id)});
    else if (!fs::is_directory(target))  // a link to a folder is not followed
      unreadable(entry.path(), "not a regular file");
  }
};

}  // namespace

MeshFileSearch find_mesh_files(const std::vector<std::string>& paths) {
  MeshFolderWalk walk;
  for (const std::string& given : paths) {
    std::error_code error;
    const fs::file_status status = fs::status(given, error);
    if (fs::is_directory(status))
      walk.walk(given, {});
    else if (fs::is_regular_file(status))
      walk.found.files.push_back({given, fs::path(given).filename().string()});
    else if (status.type() == fs::file_type::not_found)
      walk.unreadable(given, "no such file or folder");
    else if (error)
      walk.unreadable(given, error.message());
    else
      walk.unreadable(given, "not a regular file or a folder");
  }
  MeshFileSearch& found = walk.found;
  std::sort(found.files.begin(), found.files.end(),
            [](const MeshFile& a, const MeshFile& b) { return a.id < b.id; });
  std::sort(found.unreadable.begin(), found.unreadable.end(),
            [](const UnreadableEntry& a, const UnreadableEntry& b) { return a.path < b.path; });
  return std::move(found);
}

Result<std::string> file_bytes(const std::string& path) {
  return read_mesh_file_bytes(path);
}

}  // namespace reebdex
