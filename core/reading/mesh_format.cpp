#include "core/reading/mesh_format.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string>

#include "core/reading/mesh_readers.h"

namespace reebdex {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Skips whitespace and '#' comment lines: OFF and OBJ files may open with either.
std::size_t skip_blank(std::string_view bytes, std::size_t i) {
  while (i < bytes.size()) {
    if (is_space(bytes[i])) {
      ++i;
    } else if (bytes[i] == '#') {
      while (i < bytes.size() && bytes[i] != '\n') ++i;
    } else {
      break;
    }
  }
  return i;
}

std::string_view first_token(std::string_view bytes) {
  std::size_t begin = skip_blank(bytes, 0);
  std::size_t end = begin;
  while (end < bytes.size() && !is_space(bytes[end]) && bytes[end] != '#') ++end;
  return bytes.substr(begin, end - begin);
}

bool is_binary_stl(std::string_view bytes) {
  if (bytes.size() < 84) return false;
  std::uint32_t count = 0;
  for (int i = 3; i >= 0; --i) count = count << 8 | static_cast<unsigned char>(bytes[80 + i]);
  return 84 + 50 * static_cast<std::uint64_t>(count) == bytes.size();
}

bool is_ascii_stl(std::string_view bytes) {
  std::size_t i = skip_blank(bytes, 0);
  if (lower(bytes.substr(i, 5)) != "solid") return false;
  return lower(bytes.substr(i, 4096)).find("facet") != std::string::npos;
}

// Some line within the first few kilobytes starts with "v" and a blank.
bool has_obj_vertex_line(std::string_view bytes) {
  std::string_view head = bytes.substr(0, 65536);
  for (std::size_t i = 0; i + 1 < head.size(); ++i) {
    bool line_start = i == 0 || head[i - 1] == '\n';
    if (line_start && head[i] == 'v' && (head[i + 1] == ' ' || head[i + 1] == '\t')) return true;
  }
  return false;
}

// "glTF", version, then the total length, which must be the file's (little-endian u32s).
bool is_glb(std::string_view bytes) {
  if (bytes.size() < 12 || bytes.substr(0, 4) != "glTF") return false;
  std::uint32_t length = 0;
  for (int i = 3; i >= 0; --i) length = length << 8 | static_cast<unsigned char>(bytes[8 + i]);
  return length == bytes.size();
}

bool contains_ignoring_case(std::string_view bytes, std::string_view needle) {
  auto same = [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) ==
           std::tolower(static_cast<unsigned char>(b));
  };
  return std::search(bytes.begin(), bytes.end(), needle.begin(), needle.end(), same) != bytes.end();
}

// A zip (local file header first) naming the 3MF model part, whose name appears in the local
// header and again in the central directory.
bool is_3mf(std::string_view bytes) {
  return bytes.substr(0, 4) == std::string_view("PK\x03\x04", 4) &&
         contains_ignoring_case(bytes, "3D/3dmodel.model");
}

// A JSON object with an "asset" member: the one member glTF requires. Base64 data URIs hold no
// quotes, so the search cannot be fooled by embedded buffers.
bool is_gltf(std::string_view bytes) {
  std::size_t i = bytes.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  if (i == std::string_view::npos || bytes[i] != '{') return false;
  for (std::size_t at = bytes.find("\"asset\""); at != std::string_view::npos;
       at = bytes.find("\"asset\"", at + 1)) {
    std::size_t value = bytes.find_first_not_of(" \t\r\n", at + 7);
    if (value == std::string_view::npos || bytes[value] != ':') continue;
    value = bytes.find_first_not_of(" \t\r\n", value + 1);
    if (value != std::string_view::npos && bytes[value] == '{') return true;
  }
  return false;
}

bool is_collada(std::string_view bytes) {
  return bytes.substr(0, 4096).find("<COLLADA") != std::string_view::npos;
}

bool is_fbx(std::string_view bytes) {
  return bytes.substr(0, 18) == "Kaydara FBX Binary" || bytes.substr(0, 5) == "; FBX";
}

}  // namespace

MeshFormat mesh_format_from_name(std::string_view name) {
  std::size_t slash = name.find_last_of("/\\");
  if (slash != std::string_view::npos) name.remove_prefix(slash + 1);
  std::size_t dot = name.rfind('.');
  if (dot != std::string_view::npos) name.remove_prefix(dot + 1);
  std::string ext = lower(name);
  if (ext == "off") return MeshFormat::off;
  if (ext == "obj") return MeshFormat::obj;
  if (ext == "ply") return MeshFormat::ply;
  if (ext == "stl") return MeshFormat::stl;
  if (ext == "gltf") return MeshFormat::gltf;
  if (ext == "glb") return MeshFormat::glb;
  if (ext == "3mf") return MeshFormat::threemf;
  if (ext == "dae") return MeshFormat::dae;
  if (ext == "fbx") return MeshFormat::fbx;
  return MeshFormat::unknown;
}

const char* mesh_format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::off:
      return "off";
    case MeshFormat::obj:
      return "obj";
    case MeshFormat::ply:
      return "ply";
    case MeshFormat::stl:
      return "stl";
    case MeshFormat::gltf:
      return "gltf";
    case MeshFormat::glb:
      return "glb";
    case MeshFormat::threemf:
      return "3mf";
    case MeshFormat::dae:
      return "dae";
    case MeshFormat::fbx:
      return "fbx";
    case MeshFormat::unknown:
      break;
  }
  return "unknown";
}

bool is_asset_format(MeshFormat format) {
  return format == MeshFormat::gltf || format == MeshFormat::glb || format == MeshFormat::threemf ||
         format == MeshFormat::dae || format == MeshFormat::fbx;
}

MeshFormat sniff_mesh_format(std::string_view bytes) {
  // GLB first (its magic and its length field together cannot be an accident), then binary STL:
  // its free-form 80-byte header may itself start with "solid" or "ply".
  if (is_glb(bytes)) return MeshFormat::glb;
  if (is_binary_stl(bytes)) return MeshFormat::stl;
  if (bytes.substr(0, 4) == "ply\n" || bytes.substr(0, 5) == "ply\r\n") return MeshFormat::ply;
  if (is_off_keyword(first_token(bytes))) return MeshFormat::off;
  if (is_ascii_stl(bytes)) return MeshFormat::stl;
  if (is_3mf(bytes)) return MeshFormat::threemf;
  if (is_collada(bytes)) return MeshFormat::dae;
  if (is_fbx(bytes)) return MeshFormat::fbx;
  if (is_gltf(bytes)) return MeshFormat::gltf;
  if (has_obj_vertex_line(bytes)) return MeshFormat::obj;
  return MeshFormat::unknown;
}

}  // namespace reebdex
