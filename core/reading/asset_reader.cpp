#include "core/reading/asset_reader.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "core/reading/asset_import.h"
#include "core/reading/collada_references.h"
#include "core/reading/gltf_preflight.h"
#include "core/reading/mesh_readers.h"
#include "core/reading/placed_geometry_bound.h"
#include "core/reading/reader_cpu_limit.h"
#include "core/reading/reader_memory_limit.h"
#include "core/reading/reader_process.h"

namespace reebdex {
namespace {

// The reader's answer: a kind byte, then either the counts and arrays, or the error's code and
// message (lengths first). Native byte order: both ends are built from this file, together.
enum : char { kGeometry = 0, kError = 1 };
constexpr std::size_t kCountsBytes = 4 * sizeof(std::uint64_t);
constexpr std::size_t kMaxTextBytes = 1 << 16;

template <class T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

std::string encode(const Result<AssetGeometry>& read) {
  std::string out;
  if (!read) {
    out.push_back(kError);
    for (const std::string* text : {&read.error().code, &read.error().message}) {
      const std::string cut = text->substr(0, kMaxTextBytes);
      put(out, std::uint32_t(cut.size()));
      out += cut;
    }
    return out;
  }
  const AssetGeometry& g = *read;
  out.reserve(1 + kCountsBytes + g.positions.size() * sizeof(double) +
              g.triangles.size() * sizeof(std::uint32_t));
  out.push_back(kGeometry);
  put(out, std::uint64_t(g.positions.size() / 3));
  put(out, std::uint64_t(g.triangles.size() / 3));
  put(out, g.points);
  put(out, g.lines);
  out.append(reinterpret_cast<const char*>(g.positions.data()),
             g.positions.size() * sizeof(double));
  out.append(reinterpret_cast<const char*>(g.triangles.data()),
             g.triangles.size() * sizeof(std::uint32_t));
  return out;
}

// Reads a T at `at` if the answer holds one.
template <class T>
bool take(std::string_view in, std::size_t& at, T& value) {
  if (in.size() - at < sizeof value) return false;
  std::memcpy(&value, in.data() + at, sizeof value);
  at += sizeof value;
  return true;
}

Error garbled() {
  return make_error("mesh_reader_crashed",
                    "the file could not be read: the reader's answer is garbled");
}

Result<PolygonSoup> decode_error(std::string_view in) {
  std::size_t at = 1;
  std::string texts[2];
  for (std::string& text : texts) {
    std::uint32_t n = 0;
    if (!take(in, at, n) || n > kMaxTextBytes || in.size() - at < n) return garbled();
    text.assign(in.substr(at, n));
    at += n;
  }
  return make_error(texts[0], texts[1]);
}

Repair ignored_repair(std::uint64_t points, std::uint64_t lines) {
  return {"ignored_points_and_lines", int(std::min<std::uint64_t>(points + lines, INT32_MAX)),
          "ignored " + std::to_string(points) + " points and " + std::to_string(lines) +
              " line segments (only triangles are analysed)"};
}

// Every count is checked against the caps, against what a file of `input_bytes` may place (the
// reader checked it too, but a reader a hostile file took over would not) and against the
// answer's length before anything is allocated.
Result<PolygonSoup> decode(std::string_view in, const ReadOptions& options,
                           std::size_t input_bytes) {
  if (in.empty()) return garbled();
  if (in[0] == kError) return decode_error(in);
  std::size_t at = 1;
  std::uint64_t vertices = 0, triangles = 0, points = 0, lines = 0;
  if (in[0] != kGeometry || !take(in, at, vertices) || !take(in, at, triangles) ||
      !take(in, at, points) || !take(in, at, lines))
    return garbled();
  if (vertices > options.max_vertices)
    return too_many_vertices_error(vertices, options.max_vertices);
  if (triangles > options.max_faces) return too_many_faces_error(triangles, options.max_faces);
  if (auto error = check_placed_geometry(vertices, triangles, input_bytes)) return *error;
  if (in.size() - at != vertices * 3 * sizeof(double) + triangles * 3 * sizeof(std::uint32_t))
    return garbled();
  PolygonSoup soup;
  soup.positions.resize(vertices);
  for (Vec3& p : soup.positions) {
    double xyz[3];
    std::memcpy(xyz, in.data() + at, sizeof xyz);
    at += sizeof xyz;
    p = {xyz[0], xyz[1], xyz[2]};
  }
  soup.faces.resize(triangles);
  for (auto& face : soup.faces) {
    std::uint32_t abc[3];
    std::memcpy(abc, in.data() + at, sizeof abc);
    at += sizeof abc;
    face = {abc[0], abc[1], abc[2]};
  }
  if (points + lines > 0) soup.reading_repairs.push_back(ignored_repair(points, lines));
  return soup;
}

// The longest answer the caps and the input's size allow: what the parent accepts before
// reading it (a few MB for a small file, where the caps alone would let 144 MB in).
std::size_t answer_cap(const ReadOptions& options, std::size_t input_bytes) {
  const std::uint64_t v =
      std::min<std::uint64_t>(options.max_vertices, placed_vertex_bound(input_bytes));
  const std::uint64_t f =
      std::min<std::uint64_t>(options.max_faces, placed_triangle_bound(input_bytes));
  const std::uint64_t limit = std::numeric_limits<std::size_t>::max() / 64;
  if (v > limit || f > limit) return std::numeric_limits<std::size_t>::max();
  return 1 + kCountsBytes + v * 3 * sizeof(double) + f * 3 * sizeof(std::uint32_t) +
         2 * (kMaxTextBytes + 4);
}

}  // namespace

Result<PolygonSoup> read_asset(std::string_view bytes, MeshFormat format,
                               const ReadOptions& options) {
  // Refused here, before any library sees the bytes: external references, JSON our checks
  // cannot read as Assimp does, accessors outside their buffers.
  if (format == MeshFormat::gltf || format == MeshFormat::glb) {
    if (auto refused = check_gltf_before_reading(bytes, format == MeshFormat::glb)) return *refused;
  }
  if (format == MeshFormat::dae) {
    if (auto refused = refuse_collada_external_references(bytes)) return *refused;
  }
  ChildLimits limits;
  limits.max_answer_bytes = answer_cap(options, bytes.size());
  // Relative to the input, on top of what the reader maps when it starts (reader_process.h).
  limits.memory_bytes = std::min(limits.memory_bytes, reader_memory_allowance(bytes.size()));
  limits.cpu_seconds = std::min(limits.cpu_seconds, reader_cpu_seconds(bytes.size()));
  ReaderCommand command;
  command.task = "read";
  command.format = mesh_format_name(format);
  command.max_vertices = options.max_vertices;
  command.max_faces = options.max_faces;
  Result<std::string> answer = run_reader(command, bytes, limits, options.deadline);
  if (!answer) return answer.error();
  return decode(*answer, options, bytes.size());
}

std::string asset_answer(std::string_view bytes, MeshFormat format, std::uint64_t max_vertices,
                         std::uint64_t max_faces) {
  return encode(import_asset(bytes, format, max_vertices, max_faces));
}

Result<PolygonSoup> decode_asset_answer(std::string_view answer, const ReadOptions& options,
                                        std::size_t input_bytes) {
  return decode(answer, options, input_bytes);
}

}  // namespace reebdex
