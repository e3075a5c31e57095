// Wavefront OBJ: "v x y z [w | r g b]" and "f i i i ..." lines, where each corner is "i", "i/j",
// "i/j/k" or "i//k" and negative indices count back from the latest vertex. Everything else
// (vn, vt, g, o, s, usemtl, mtllib, l, ...) is skipped. '#' starts a comment; a face line
// ending in '\' goes on on the next line.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/reading/mesh_readers.h"
#include "core/reading/text_scanner.h"

namespace reebdex {
namespace {

class ObjReader {
 public:
  ObjReader(std::string_view bytes, const ReadOptions& options)
      : s_(bytes, '#'), options_(options) {}

  Result<PolygonSoup> read() {
    for (std::string_view keyword = s_.next_token(); !keyword.empty(); keyword = s_.next_token()) {
      std::optional<Error> error = deadline_error_at(options_.deadline, ++steps_);
      if (error) return *error;
      if (keyword == "v") {
        error = read_vertex();
      } else if (keyword == "f") {
        error = read_face();
      }
      if (error) return *error;
      s_.skip_line();
    }
    if (soup_.positions.empty()) return empty_error("the OBJ file has no vertices");
    return std::move(soup_);
  }

 private:
  std::optional<Error> read_vertex() {
    if (soup_.positions.size() >= options_.max_vertices)
      return too_many_vertices_error(soup_.positions.size() + 1, options_.max_vertices);
    Vec3 p;
    double* coords[3] = {&p.x, &p.y, &p.z};
    for (double* c : coords) {
      std::string_view token = s_.next_token_on_line();
      if (token.empty()) return parse_error(s_.line(), "a vertex needs three coordinates");
      if (!parse_double(token, *c))
        return parse_error(s_.line(), "expected a coordinate, got " + quote_token(token));
    }
    soup_.positions.push_back(p);
    return std::nullopt;
  }

  std::optional<Error> read_face() {
    if (soup_.faces.size() >= options_.max_faces)
      return too_many_faces_error(soup_.faces.size() + 1, options_.max_faces);
    std::vector<std::int64_t> face;
    face.reserve(4);
    for (std::string_view token = s_.next_token_on_line(); !token.empty();
         token = s_.next_token_on_line()) {
      // A backslash ending a line continues the face on the next one (the OBJ specification's
      // line continuation, which some exporters use for long polygons).
      if (token == "\\" && s_.at_line_end()) {
        s_.skip_line();
        continue;
      }
      std::int64_t index = 0;
      if (auto error = corner_index(token, index)) return error;
      face.push_back(index);
    }
    soup_.faces.push_back(std::move(face));
    return std::nullopt;
  }

  // The vertex part of a corner, made 0-based. Positive indices beyond the vertices read so far
  // are kept (validation reports them once the whole file is known).
  std::optional<Error> corner_index(std::string_view token, std::int64_t& index) {
    std::string_view vertex = token.substr(0, token.find('/'));
    if (!parse_int(vertex, index))
      return parse_error(s_.line(), "expected a face vertex index, got " + quote_token(token));
    std::int64_t count = static_cast<std::int64_t>(soup_.positions.size());
    if (index == 0 || index < -count)
      return make_error("mesh_index_out_of_range",
                        "line " + std::to_string(s_.line()) + ": face " +
                            std::to_string(soup_.faces.size()) + " has vertex index " +
                            std::string(vertex) + " with " + std::to_string(count) +
                            " vertices defined so far (OBJ indices start at 1)");
    index = index > 0 ? index - 1 : count + index;
    return std::nullopt;
  }

  TextScanner s_;
  const ReadOptions& options_;
  std::uint64_t steps_ = 0;  // lines read, for the deadline checks
  PolygonSoup soup_;
};

}  // namespace

Result<PolygonSoup> read_obj(std::string_view bytes, const ReadOptions& options) {
  return ObjReader(bytes, options).read();
}

}  // namespace reebdex
