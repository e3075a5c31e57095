// STL, ASCII ("solid .. facet normal .. outer loop, vertex x3, endloop endfacet .. endsolid") and
// binary (80-byte header, uint32 triangle count, 50 bytes per triangle). Every triangle brings
// three new positions; cleaning merges the duplicates.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/reading/byte_reader.h"
#include "core/reading/mesh_readers.h"
#include "core/reading/text_scanner.h"

namespace reebdex {
namespace {

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kTriangleBytes = 50;

std::uint32_t announced_triangles(std::string_view bytes) {
  ByteReader r(bytes, 80, /*big_endian=*/false);
  std::uint32_t count = 0;
  r.read(count);
  return count;
}

// A binary file may also start with "solid"; it is ASCII only if it reads as text.
bool is_ascii(std::string_view bytes) {
  if (bytes.size() >= kHeaderBytes &&
      kHeaderBytes + kTriangleBytes * std::uint64_t{announced_triangles(bytes)} == bytes.size())
    return false;
  TextScanner s(bytes, 0);
  if (!equals_keyword(s.next_token(), "solid")) return false;
  // Text never holds a NUL byte; a binary file soon does (the high bytes of its triangle count).
  return bytes.substr(0, 1024).find('\0') == std::string_view::npos;
}

std::optional<Error> check_positions(std::uint64_t triangles, const ReadOptions& options) {
  if (3 * triangles > options.max_vertices)
    return too_many_vertices_error(3 * triangles, options.max_vertices);
  if (triangles > options.max_faces) return too_many_faces_error(triangles, options.max_faces);
  return std::nullopt;
}

Result<PolygonSoup> read_binary_stl(std::string_view bytes, const ReadOptions& options) {
  if (bytes.size() < kHeaderBytes) return truncated_error("a binary STL header has 84 bytes");
  std::uint64_t count = announced_triangles(bytes);
  if (count == 0) return empty_error("the binary STL holds no triangles");
  if (auto error = check_positions(count, options)) return *error;
  // Trailing bytes beyond the announced triangles are tolerated; missing ones are not.
  if (!can_hold(bytes.size() - kHeaderBytes, count, kTriangleBytes))
    return truncated_error("the header announces " + std::to_string(count) +
                           " triangles but only " + std::to_string(bytes.size()) +
                           " bytes are there");
  PolygonSoup soup;
  soup.positions.resize(3 * count);
  soup.faces.resize(count);
  ByteReader r(bytes, kHeaderBytes, /*big_endian=*/false);
  for (std::uint64_t t = 0; t < count; ++t) {
    if (auto stop = deadline_error_at(options.deadline, t)) return *stop;
    r.skip(12);  // the normal, recomputed from the vertices when needed
    for (std::uint64_t k = 0; k < 3; ++k) {
      float c[3] = {0, 0, 0};
      r.read(c[0]), r.read(c[1]), r.read(c[2]);
      soup.positions[3 * t + k] = {c[0], c[1], c[2]};
    }
    r.skip(2);  // attribute byte count
    soup.faces[t] = {static_cast<std::int64_t>(3 * t), static_cast<std::int64_t>(3 * t + 1),
                     static_cast<std::int64_t>(3 * t + 2)};
  }
  return soup;
}

class AsciiStlReader {
 public:
  AsciiStlReader(std::string_view bytes, const ReadOptions& options)
      : s_(bytes, 0), options_(options) {}

  Result<PolygonSoup> read() {
    for (std::string_view token = s_.next_token(); !token.empty(); token = s_.next_token()) {
      std::optional<Error> error = deadline_error_at(options_.deadline, ++steps_);
      if (error) return *error;
      if (equals_keyword(token, "solid") || equals_keyword(token, "endsolid")) {
        s_.skip_line();  // the solid's name
      } else if (equals_keyword(token, "facet")) {
        error = read_facet();
      } else {
        error = unexpected(token, "\"facet\"");
      }
      if (error) return *error;
    }
    if (soup_.positions.empty()) return empty_error("the STL file holds no facets");
    return std::move(soup_);
  }

 private:
  // A token that is not what was expected: a file cut in the middle of its last token (nothing
  // follows it) is truncated, anything else garbled.
  Error unexpected(std::string_view token, const std::string& expected) {
    if (s_.at_end())
      return truncated_error("the file ends in the middle of " + quote_token(token) +
                             " (expected " + expected + ")");
    return parse_error(s_.line(), "expected " + expected + ", got " + quote_token(token));
  }

  std::optional<Error> expect(std::string_view keyword) {
    std::string_view token = s_.next_token();
    if (token.empty()) return truncated_error("expected \"" + std::string(keyword) + "\"");
    if (!equals_keyword(token, keyword)) {
      std::string quoted = "\"";  // appended, not prepended: GCC 12 -Wrestrict false positive
      quoted.append(keyword).append("\"");
      return unexpected(token, quoted);
    }
    return std::nullopt;
  }

  std::optional<Error> read_number(double& out) {
    std::string_view token = s_.next_token();
    if (token.empty()) return truncated_error("a facet is incomplete");
    if (!parse_double(token, out)) return unexpected(token, "a number");
    return std::nullopt;
  }

  // "facet" was read: "normal nx ny nz outer loop (vertex x y z)+ endloop endfacet".
  std::optional<Error> read_facet() {
    if (soup_.faces.size() >= options_.max_faces)
      return too_many_faces_error(soup_.faces.size() + 1, options_.max_faces);
    double normal = 0;
    if (auto error = expect("normal")) return error;
    for (int i = 0; i < 3; ++i)
      if (auto error = read_number(normal)) return error;
    if (auto error = expect("outer")) return error;
    if (auto error = expect("loop")) return error;
    std::vector<std::int64_t> face;
    face.reserve(3);
    for (std::string_view token = s_.next_token(); !equals_keyword(token, "endloop");
         token = s_.next_token()) {
      if (token.empty()) return truncated_error("a facet is incomplete");
      if (!equals_keyword(token, "vertex")) return unexpected(token, "\"vertex\"");
      if (soup_.positions.size() >= options_.max_vertices)
        return too_many_vertices_error(soup_.positions.size() + 1, options_.max_vertices);
      Vec3 p;
      for (double* c : {&p.x, &p.y, &p.z})
        if (auto error = read_number(*c)) return error;
      face.push_back(static_cast<std::int64_t>(soup_.positions.size()));
      soup_.positions.push_back(p);
    }
    if (auto error = expect("endfacet")) return error;
    soup_.faces.push_back(std::move(face));
    return std::nullopt;
  }

  TextScanner s_;
  const ReadOptions& options_;
  std::uint64_t steps_ = 0;  // tokens read, for the deadline checks
  PolygonSoup soup_;
};

}  // namespace

Result<PolygonSoup> read_stl(std::string_view bytes, const ReadOptions& options) {
  if (is_ascii(bytes)) return AsciiStlReader(bytes, options).read();
  return read_binary_stl(bytes, options);
}

}  // namespace reebdex
