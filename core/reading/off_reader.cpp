// OFF (Geomview Object File Format): "[ST][C][N][4][n]OFF", counts "V F E" (on the same line or
// the next), V vertex lines whose extra columns (normals, colours, texture coordinates) are
// skipped, then F faces "n i1 .. in [colour]". '#' starts a comment. "OFF BINARY" is the
// big-endian binary variant.
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "core/reading/byte_reader.h"
#include "core/reading/mesh_readers.h"
#include "core/reading/text_scanner.h"

namespace reebdex {
namespace {

struct OffFlags {
  bool texture = false, colour = false, normal = false, four = false, dimension_given = false;
};

OffFlags off_flags(std::string_view keyword) {
  OffFlags flags;
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  flags.texture = prefix.find("ST") != std::string_view::npos;
  flags.colour = prefix.find('C') != std::string_view::npos;
  flags.normal = prefix.find('N') != std::string_view::npos;
  flags.four = prefix.find('4') != std::string_view::npos;
  flags.dimension_given = prefix.find('n') != std::string_view::npos;
  return flags;
}

std::string count_text(std::uint64_t i, std::uint64_t n) {
  return std::to_string(i) + " of " + std::to_string(n);
}

// Counts announced by the header, checked against the caps and against what the remaining bytes
// can possibly hold before anything is reserved.
std::optional<Error> check_counts(std::int64_t vertices, std::int64_t faces, std::size_t remaining,
                                  std::uint64_t vertex_bytes, std::uint64_t face_bytes,
                                  const ReadOptions& options) {
  if (vertices == 0) return empty_error("the OFF header announces no vertices");
  if (static_cast<std::uint64_t>(vertices) > options.max_vertices)
    return too_many_vertices_error(vertices, options.max_vertices);
  if (static_cast<std::uint64_t>(faces) > options.max_faces)
    return too_many_faces_error(faces, options.max_faces);
  // One byte of slack: the last record needs no trailing separator.
  std::size_t budget = remaining + 1;
  if (!can_hold(budget, vertices, vertex_bytes) ||
      !can_hold(budget - vertices * vertex_bytes, faces, face_bytes))
    return truncated_error("the header announces " + std::to_string(vertices) + " vertices and " +
                           std::to_string(faces) + " faces but only " + std::to_string(remaining) +
                           " bytes follow");
  return std::nullopt;
}

class TextOffReader {
 public:
  TextOffReader(TextScanner& scanner, const ReadOptions& options)
      : s_(scanner), options_(options) {}

  Result<PolygonSoup> read(std::string_view first_count_token, const OffFlags& flags) {
    std::string_view token = first_count_token;
    if (flags.dimension_given) {
      std::int64_t dimension = 0;
      if (!parse_int(token, dimension) || dimension < 3)
        return parse_error(s_.line(), "unsupported nOFF dimension " + quote_token(token));
      token = s_.next_token();
    }
    std::int64_t vertices = 0, faces = 0;
    if (auto error = read_count(token, "vertex count", vertices)) return *error;
    if (auto error = read_count(s_.next_token(), "face count", faces)) return *error;
    s_.skip_line();  // the edge count, unused
    if (auto error = check_counts(vertices, faces, s_.remaining(), 6, 2, options_)) return *error;
    PolygonSoup soup;
    soup.positions.resize(vertices);
    soup.faces.resize(faces);
    for (std::int64_t i = 0; i < vertices; ++i) {
      if (auto stop = deadline_error_at(options_.deadline, i)) return *stop;
      if (auto error = read_vertex(i, vertices, soup.positions[i])) return *error;
    }
    for (std::int64_t i = 0; i < faces; ++i) {
      if (auto stop = deadline_error_at(options_.deadline, i)) return *stop;
      if (auto error = read_face(i, faces, soup.faces[i])) return *error;
    }
    return soup;
  }

 private:
  std::optional<Error> read_count(std::string_view token, const char* what, std::int64_t& out) {
    if (token.empty()) return truncated_error(std::string("no ") + what + " in the OFF header");
    if (!parse_int(token, out) || out < 0)
      return parse_error(s_.line(),
                         std::string("expected the ") + what + ", got " + quote_token(token));
    return std::nullopt;
  }

  std::optional<Error> read_vertex(std::int64_t i, std::int64_t n, Vec3& p) {
    double* coords[3] = {&p.x, &p.y, &p.z};
    for (double* c : coords) {
      std::string_view token = s_.next_token();
      if (token.empty()) return truncated_error("vertex " + count_text(i, n) + " is missing");
      if (!parse_double(token, *c))
        return parse_error(s_.line(), "vertex " + std::to_string(i) +
                                          ": expected a coordinate, got " + quote_token(token));
    }
    s_.skip_line();  // colours, normals, texture coordinates
    return std::nullopt;
  }

  std::optional<Error> read_face(std::int64_t i, std::int64_t n, std::vector<std::int64_t>& face) {
    std::string_view token = s_.next_token();
    if (token.empty()) return truncated_error("face " + count_text(i, n) + " is missing");
    std::int64_t size = 0;
    if (!parse_int(token, size) || size < 0)
      return parse_error(s_.line(), "face " + std::to_string(i) +
                                        ": expected a vertex count, got " + quote_token(token));
    if (!can_hold(s_.remaining() + 1, size, 2))
      return truncated_error("face " + count_text(i, n) + " announces " + std::to_string(size) +
                             " vertices");
    face.resize(size);
    for (std::int64_t& index : face) {
      token = s_.next_token();
      if (token.empty()) return truncated_error("face " + count_text(i, n) + " is incomplete");
      if (!parse_int(token, index))
        return parse_error(s_.line(), "face " + std::to_string(i) +
                                          ": expected a vertex index, got " + quote_token(token));
    }
    s_.skip_line();  // face colour
    return std::nullopt;
  }

  TextScanner& s_;
  const ReadOptions& options_;
};

// Binary OFF: big-endian int32 counts, float32 vertex records (coordinates first), faces as int32
// n, n int32 indices, int32 colour count, that many float32.
Result<PolygonSoup> read_binary_off(std::string_view bytes, std::size_t start,
                                    const OffFlags& flags, const ReadOptions& options) {
  ByteReader r(bytes, start, /*big_endian=*/true);
  std::int32_t vertices = 0, faces = 0, edges = 0;
  if (!r.read(vertices) || !r.read(faces) || !r.read(edges))
    return truncated_error("the binary OFF header is incomplete");
  if (vertices < 0 || faces < 0) return parse_error(1, "negative counts in the binary OFF header");
  int floats = (flags.four ? 4 : 3) + (flags.normal ? 3 : 0) + (flags.colour ? 4 : 0) +
               (flags.texture ? 2 : 0);
  if (auto error = check_counts(vertices, faces, r.remaining(), 4 * floats, 8, options))
    return *error;
  PolygonSoup soup;
  soup.positions.resize(vertices);
  for (Vec3& p : soup.positions) {
    float c[3];
    if (!r.read(c[0]) || !r.read(c[1]) || !r.read(c[2]) || !r.skip(4 * (floats - 3)))
      return truncated_error("the binary OFF vertices are incomplete");
    p = {c[0], c[1], c[2]};
  }
  soup.faces.resize(faces);
  std::uint64_t read_faces = 0;
  for (std::vector<std::int64_t>& face : soup.faces) {
    if (auto stop = deadline_error_at(options.deadline, read_faces++)) return *stop;
    std::int32_t size = 0, colours = 0;
    if (!r.read(size)) return truncated_error("the binary OFF faces are incomplete");
    if (size < 0 || !can_hold(r.remaining(), size, 4))
      return truncated_error("a binary OFF face announces " + std::to_string(size) + " vertices");
    face.resize(size);
    for (std::int64_t& index : face) {
      std::int32_t value = 0;
      r.read(value);
      index = value;
    }
    if (!r.read(colours) || colours < 0 || !r.skip(4 * static_cast<std::size_t>(colours)))
      return truncated_error("the binary OFF faces are incomplete");
  }
  return soup;
}

}  // namespace

bool is_off_keyword(std::string_view token) {
  if (token.size() < 3 || token.substr(token.size() - 3) != "OFF") return false;
  for (char c : token.substr(0, token.size() - 3))
    if (!std::strchr("STCN4n", c)) return false;
  return true;
}

Result<PolygonSoup> read_off(std::string_view bytes, const ReadOptions& options) {
  TextScanner scanner(bytes, '#');
  std::string_view token = scanner.next_token();
  if (token.empty()) return empty_error("the OFF file holds no data");
  OffFlags flags;
  if (is_off_keyword(token)) {
    flags = off_flags(token);
    token = scanner.next_token_on_line();
    if (token == "BINARY") {
      scanner.skip_line();
      return read_binary_off(bytes, scanner.position(), flags, options);
    }
    if (token.empty()) token = scanner.next_token();
  } else {
    std::int64_t ignored = 0;
    if (!parse_int(token, ignored))  // the keyword is optional; counts may come first
      return parse_error(scanner.line(), "expected an OFF header, got " + quote_token(token));
  }
  return TextOffReader(scanner, options).read(token, flags);
}

}  // namespace reebdex
