// PLY (Stanford polygon file), ASCII and binary of either endianness. Reads x, y, z of the vertex
// element (any scalar type) and the vertex_indices / vertex_index list of the face element (any
// count and index types); every other property and element is skipped, in every encoding.
#include <cmath>
#include <optional>
#include <string>

#include "core/reading/byte_reader.h"
#include "core/reading/mesh_readers.h"
#include "core/reading/ply_header.h"
#include "core/reading/text_scanner.h"

namespace reebdex {
namespace {

// Values of an ASCII body: one token each.
class AsciiSource {
 public:
  AsciiSource(std::string_view bytes, const PlyHeader& header)
      : s_(bytes, 0, header.data_start, header.data_line) {}

  bool read_double(PlyType, double& out) { return parse_double(take(), out); }
  bool read_int(PlyType, std::int64_t& out) {
    std::string_view token = take();
    double value = 0;
    if (parse_int(token, out)) return true;
    // Some writers print integral list counts or indices as "3.0".
    if (!parse_double(token, value) || value != std::floor(value) || std::fabs(value) > 9e15)
      return false;
    out = static_cast<std::int64_t>(value);
    return true;
  }
  bool skip(PlyType) { return !take().empty(); }
  bool skip_bytes(std::size_t) { return false; }  // no fixed-size records in text
  bool can_hold_items(std::int64_t count, PlyType) const {
    return can_hold(s_.remaining() + 1, count, 2);
  }
  static std::uint64_t min_bytes(PlyType) { return 2; }  // a digit and a separator

  Error failure(const std::string& context) const {
    if (token_.empty()) return truncated_error(context);
    return parse_error(s_.line(), context + ": expected a number, got " + quote_token(token_));
  }
  std::size_t remaining() const { return s_.remaining() + 1; }  // last value needs no separator

 private:
  std::string_view take() { return token_ = s_.next_token(); }

  TextScanner s_;
  std::string_view token_ = "?";
};

// Values of a binary body.
class BinarySource {
 public:
  BinarySource(std::string_view bytes, const PlyHeader& header)
      : r_(bytes, header.data_start, header.encoding == PlyEncoding::binary_big_endian) {}

  bool read_double(PlyType type, double& out) {
    switch (type) {
      case PlyType::int8:
        return read_as<std::int8_t>(out);
      case PlyType::uint8:
        return read_as<std::uint8_t>(out);
      case PlyType::int16:
        return read_as<std::int16_t>(out);
      case PlyType::uint16:
        return read_as<std::uint16_t>(out);
      case PlyType::int32:
        return read_as<std::int32_t>(out);
      case PlyType::uint32:
        return read_as<std::uint32_t>(out);
      case PlyType::float32:
        return read_as<float>(out);
      case PlyType::float64:
        return read_as<double>(out);
    }
    return false;
  }
  bool read_int(PlyType type, std::int64_t& out) {
    double value = 0;
    if (!read_double(type, value)) return false;
    bad_value_ = !(std::fabs(value) <= 9e15) || value != std::floor(value);
    out = bad_value_ ? 0 : static_cast<std::int64_t>(value);
    return !bad_value_;
  }
  bool skip(PlyType type) { return r_.skip(ply_type_size(type)); }
  bool skip_bytes(std::size_t n) { return r_.skip(n); }
  bool can_hold_items(std::int64_t count, PlyType type) const {
    return can_hold(r_.remaining(), count, ply_type_size(type));
  }
  static std::uint64_t min_bytes(PlyType type) { return ply_type_size(type); }

  Error failure(const std::string& context) const {
    if (bad_value_) return make_error("mesh_parse_error", context + ": not an integer");
    return truncated_error(context);
  }
  std::size_t remaining() const { return r_.remaining(); }

 private:
  template <class T>
  bool read_as(double& out) {
    T value;
    if (!r_.read(value)) return false;
    out = static_cast<double>(value);
    return true;
  }

  ByteReader r_;
  bool bad_value_ = false;
};

template <class Source>
class BodyReader {
 public:
  BodyReader(Source& source, const PlyHeader& header, const ReadOptions& options)
      : src_(source), header_(header), options_(options) {}

  Result<PolygonSoup> read() {
    if (auto error = check_sizes()) return *error;
    for (const PlyElement& element : header_.elements) {
      std::optional<Error> error;
      if (element.name == "vertex") {
        error = read_vertices(element);
      } else if (element.name == "face") {
        error = read_faces(element);
      } else {
        error = skip_element(element);
      }
      if (error) return *error;
    }
    return std::move(soup_);
  }

 private:
  std::optional<Error> check_sizes() const {
    const PlyElement* vertices = find_element("vertex");
    const PlyElement* faces = find_element("face");
    if (!vertices || vertices->count == 0) return empty_error("the PLY file has no vertices");
    if (vertices->count > options_.max_vertices)
      return too_many_vertices_error(vertices->count, options_.max_vertices);
    if (faces && faces->count > options_.max_faces)
      return too_many_faces_error(faces->count, options_.max_faces);
    std::size_t budget = src_.remaining();
    for (const PlyElement& element : header_.elements) {
      std::uint64_t bytes = min_record_bytes(element);
      if (!can_hold(budget, element.count, bytes))
        return truncated_error("the header announces " + std::to_string(element.count) + " " +
                               element.name + " records, more than the remaining " +
                               std::to_string(src_.remaining()) + " bytes can hold");
      budget -= element.count * bytes;
    }
    return std::nullopt;
  }

  const PlyElement* find_element(std::string_view name) const {
    for (const PlyElement& element : header_.elements)
      if (element.name == name) return &element;
    return nullptr;
  }

  static std::uint64_t min_record_bytes(const PlyElement& element) {
    std::uint64_t bytes = 0;
    for (const PlyProperty& p : element.properties)
      bytes += Source::min_bytes(p.is_list ? p.count_type : p.type);
    return bytes;
  }

  std::optional<Error> read_vertices(const PlyElement& element) {
    int axes[3] = {element.find("x", false), element.find("y", false), element.find("z", false)};
    if (axes[0] < 0 || axes[1] < 0 || axes[2] < 0)
      return make_error("mesh_parse_error", "the PLY vertex element lacks x, y or z");
    soup_.positions.resize(element.count);
    for (std::uint64_t v = 0; v < element.count; ++v) {
      if (auto stop = deadline_error_at(options_.deadline, v)) return stop;
      double* coords[3] = {&soup_.positions[v].x, &soup_.positions[v].y, &soup_.positions[v].z};
      for (int k = 0; k < static_cast<int>(element.properties.size()); ++k) {
        const PlyProperty& p = element.properties[k];
        int axis = k == axes[0] ? 0 : k == axes[1] ? 1 : k == axes[2] ? 2 : -1;
        bool ok = axis >= 0 ? src_.read_double(p.type, *coords[axis]) : skip_property(p);
        if (!ok)
          return src_.failure("vertex " + std::to_string(v) + " of " +
                              std::to_string(element.count));
      }
    }
    return std::nullopt;
  }

  std::optional<Error> read_faces(const PlyElement& element) {
    int list = element.find("vertex_indices", true);
    if (list < 0) list = element.find("vertex_index", true);
    if (list < 0)
      return make_error("mesh_parse_error", "the PLY face element has no vertex_indices list");
    soup_.faces.resize(element.count);
    for (std::uint64_t f = 0; f < element.count; ++f) {
      if (auto stop = deadline_error_at(options_.deadline, f)) return stop;
      // Named only on failure: building the name for each of 4M faces took a tenth of the read.
      auto context = [&] {
        return "face " + std::to_string(f) + " of " + std::to_string(element.count);
      };
      for (int k = 0; k < static_cast<int>(element.properties.size()); ++k) {
        const PlyProperty& p = element.properties[k];
        if (k == list) {
          if (auto error = read_indices(p, soup_.faces[f], context)) return error;
        } else if (!skip_property(p)) {
          return src_.failure(context());
        }
      }
    }
    return std::nullopt;
  }

  template <class Context>
  std::optional<Error> read_indices(const PlyProperty& p, std::vector<std::int64_t>& face,
                                    const Context& context) {
    std::int64_t count = 0;
    if (!src_.read_int(p.count_type, count)) return src_.failure(context());
    if (count < 0) return make_error("mesh_parse_error", context() + ": negative vertex count");
    if (!src_.can_hold_items(count, p.type))
      return truncated_error(context() + " announces " + std::to_string(count) + " vertices");
    face.resize(count);
    for (std::int64_t& index : face)
      if (!src_.read_int(p.type, index)) return src_.failure(context());
    return std::nullopt;
  }

  bool skip_property(const PlyProperty& p) {
    if (!p.is_list) return src_.skip(p.type);
    std::int64_t count = 0;
    if (!src_.read_int(p.count_type, count) || count < 0 || !src_.can_hold_items(count, p.type))
      return false;
    for (std::int64_t i = 0; i < count; ++i)
      if (!src_.skip(p.type)) return false;
    return true;
  }

  std::optional<Error> skip_element(const PlyElement& element) {
    // Records without properties hold nothing, whatever their count (which no size check bounds).
    if (element.properties.empty()) return std::nullopt;
    std::size_t fixed = 0;
    bool has_list = false;
    for (const PlyProperty& p : element.properties) {
      has_list = has_list || p.is_list;
      fixed += ply_type_size(p.type);
    }
    // Binary records without lists have one size: skip them at once.
    if (!has_list && src_.skip_bytes(fixed * element.count)) return std::nullopt;
    for (std::uint64_t i = 0; i < element.count; ++i)
      for (const PlyProperty& p : element.properties)
        if (!skip_property(p))
          return src_.failure(element.name + " " + std::to_string(i) + " of " +
                              std::to_string(element.count));
    return std::nullopt;
  }

  Source& src_;
  const PlyHeader& header_;
  const ReadOptions& options_;
  PolygonSoup soup_;
};

template <class Source>
Result<PolygonSoup> read_body(std::string_view bytes, const PlyHeader& header,
                              const ReadOptions& options) {
  Source source(bytes, header);
  return BodyReader<Source>(source, header, options).read();
}

}  // namespace

Result<PolygonSoup> read_ply(std::string_view bytes, const ReadOptions& options) {
  Result<PlyHeader> header = parse_ply_header(bytes);
  if (!header) return header.error();
  if (header->encoding == PlyEncoding::ascii)
    return read_body<AsciiSource>(bytes, *header, options);
  return read_body<BinarySource>(bytes, *header, options);
}

}  // namespace reebdex
