#include "core/reading/mesh_format.h"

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
    case MeshFormat::unknown:
      break;
  }
  return "unknown";
}

MeshFormat sniff_mesh_format(std::string_view bytes) {
  // Binary STL first: its free-form 80-byte header may itself start with "solid" or "ply".
  if (is_binary_stl(bytes)) return MeshFormat::stl;
  if (bytes.substr(0, 4) == "ply\n" || bytes.substr(0, 5) == "ply\r\n") return MeshFormat::ply;
  if (is_off_keyword(first_token(bytes))) return MeshFormat::off;
  if (is_ascii_stl(bytes)) return MeshFormat::stl;
  if (has_obj_vertex_line(bytes)) return MeshFormat::obj;
  return MeshFormat::unknown;
}

}  // namespace reebdex
