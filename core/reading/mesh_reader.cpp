#include "core/reading/mesh_reader.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <new>
#include <system_error>

#include "core/reading/asset_reader.h"
#include "core/reading/gltf_buffers.h"
#include "core/reading/mesh_readers.h"
#include "core/reading/soup_validation.h"
#include "core/reading/text_scanner.h"

namespace reebdex {
namespace {

// Nothing but whitespace and '#' comment lines.
bool is_blank(std::string_view bytes) {
  TextScanner scanner(bytes, '#');
  return scanner.next_token().empty();
}

Result<PolygonSoup> dispatch(std::string_view bytes, MeshFormat format,
                             const ReadOptions& options) {
  switch (format) {
    case MeshFormat::off:
      return read_off(bytes, options);
    case MeshFormat::obj:
      return read_obj(bytes, options);
    case MeshFormat::ply:
      return read_ply(bytes, options);
    case MeshFormat::stl:
      return read_stl(bytes, options);
    case MeshFormat::gltf:
    case MeshFormat::glb:
    case MeshFormat::threemf:
    case MeshFormat::dae:
    case MeshFormat::fbx:
      return read_asset(bytes, format, options);
    case MeshFormat::unknown:
      break;
  }
  return make_error("mesh_format_unknown",
                    "not an OFF, OBJ, PLY, STL, glTF, GLB, 3MF, Collada or FBX file (name the "
                    "format or use a known extension)");
}

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

}  // namespace

Result<PolygonSoup> read_mesh(std::string_view bytes, MeshFormat format,
                              const ReadOptions& options) {
  try {
    if (is_blank(bytes)) return empty_error("the file is empty");
    if (format == MeshFormat::unknown) format = sniff_mesh_format(bytes);
    Result<PolygonSoup> soup = dispatch(bytes, format, options);
    if (!soup) return soup;
    if (soup->positions.empty()) return empty_error("the file has no vertices");
    if (auto error = validate_soup(*soup, options.max_vertices)) return *error;
    return soup;
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory to read the mesh");
  }
}

Result<std::string> read_mesh_file_bytes(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file)
    return make_error("io_error",
                      "cannot open " + path + ": " + std::generic_category().message(errno));
  struct stat status {};
  if (fstat(fileno(file.get()), &status) != 0 || S_ISDIR(status.st_mode))
    return make_error("io_error", "cannot read " + path + " (not a file)");
  std::string bytes;
  try {
    if (S_ISREG(status.st_mode)) bytes.reserve(static_cast<std::size_t>(status.st_size));
    char buffer[1 << 16];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) bytes.append(buffer, n);
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory to read " + path);
  }
  if (std::ferror(file.get())) return make_error("io_error", "cannot read " + path);
  MeshFormat format = mesh_format_from_name(path);
  if (format == MeshFormat::unknown) format = sniff_mesh_format(bytes);
  if (format != MeshFormat::gltf) return bytes;
  try {
    return embed_gltf_buffers(
        bytes, folder_buffer_loader(std::filesystem::path(path).parent_path().string()));
  } catch (const std::bad_alloc&) {
    return make_error("out_of_memory", "not enough memory to read " + path);
  }
}

Result<PolygonSoup> read_mesh_file(const std::string& path, const ReadOptions& options) {
  Result<std::string> bytes = read_mesh_file_bytes(path);
  if (!bytes) return bytes.error();
  return read_mesh(*bytes, mesh_format_from_name(path), options);
}

}  // namespace reebdex
