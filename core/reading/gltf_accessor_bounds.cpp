#include "core/reading/gltf_accessor_bounds.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/reading/gltf_data_uri.h"

namespace reebdex {
namespace {

using nlohmann::json;
using u64 = std::uint64_t;

constexpr u64 kMaxInteger = 0x7fffffff;

Error bound_error(const std::string& what) {
  return make_error("mesh_parse_error", "the glTF's " + what);
}

// The whole, non-negative member `key` of `object`; `fallback` when absent (none: required).
Result<u64> integer(const json& object, const std::string& where, const char* key,
                    std::optional<u64> fallback, u64 min = 0) {
  const auto it = object.find(key);
  if (it == object.end()) {
    if (fallback) return *fallback;
    return bound_error(where + "." + key + " is missing");
  }
  if (!it->is_number_unsigned() || it->get<u64>() > kMaxInteger || it->get<u64>() < min)
    return bound_error(where + "." + key + " is not a whole number from " + std::to_string(min) +
                       " to 2^31 - 1");
  return it->get<u64>();
}

// The objects of the top-level array `key` (absent: none).
Result<std::vector<const json*>> objects_of(const json& parent, const std::string& where,
                                            const char* key) {
  std::vector<const json*> out;
  const auto it = parent.find(key);
  if (it == parent.end()) return out;
  if (!it->is_array()) return bound_error(where + key + " is not an array");
  for (std::size_t i = 0; i < it->size(); ++i) {
    if (!(*it)[i].is_object())
      return bound_error(where + key + "[" + std::to_string(i) + "] is not an object");
    out.push_back(&(*it)[i]);
  }
  return out;
}

u64 component_bytes(u64 type) {
  switch (type) {
    case 5120:
    case 5121:
      return 1;  // BYTE, UNSIGNED_BYTE
    case 5122:
    case 5123:
      return 2;  // SHORT, UNSIGNED_SHORT
    case 5125:
    case 5126:
      return 4;  // UNSIGNED_INT, FLOAT
    default:
      return 0;
  }
}

u64 components_of(const json& type) {
  if (!type.is_string()) return 0;
  const std::string& t = type.get_ref<const std::string&>();
  for (auto [name, n] : {std::pair{"SCALAR", 1},
                         {"VEC2", 2},
                         {"VEC3", 3},
                         {"VEC4", 4},
                         {"MAT2", 4},
                         {"MAT3", 9},
                         {"MAT4", 16}})
    if (t == name) return u64(n);
  return 0;
}

struct Buffer {
  u64 length = 0;
  std::optional<std::string_view> bytes;  // the BIN chunk, or a data: URI's payload if raw
  std::optional<GltfDataUri> base64;      // decoded when first needed
  std::optional<std::string> decoded;
};

struct View {
  u64 buffer = 0, offset = 0, length = 0, stride = 0;
};

class BoundsCheck {
 public:
  BoundsCheck(const json& root, bool glb, std::optional<std::string_view> bin)
      : root_(root), glb_(glb), bin_(bin) {}

  std::optional<Error> run(std::size_t input_bytes) {
    if (auto e = read_buffers()) return e;
    if (auto e = read_views()) return e;
    if (auto e = check_accessors()) return e;
    if (auto e = check_draco()) return e;
    const u64 bound = std::max<u64>(kMinUnbackedAccessorBytes,
                                    u64(input_bytes) * kUnbackedAccessorBytesPerInputByte);
    if (unbacked_bytes_ > bound)
      return make_error("mesh_expansion_limit",
                        "the glTF's accessors without a bufferView (zeros, or Draco's decoded "
                        "data) would take " +
                            std::to_string(unbacked_bytes_) + " bytes, more than " +
                            std::to_string(bound) +
                            " for a file of this size: send the geometry in buffers");
    return std::nullopt;
  }

 private:
  std::optional<Error> read_buffers() {
    auto buffers = objects_of(root_, "", "buffers");
    if (!buffers) return buffers.error();
    for (std::size_t i = 0; i < buffers->size(); ++i) {
      const json& b = *(*buffers)[i];
      const std::string where = "buffers[" + std::to_string(i) + "]";
      auto declared = integer(b, where, "byteLength", std::nullopt);
      if (!declared) return declared.error();
      Buffer buffer;
      u64 real = 0;
      if (glb_ && i == 0) {
        buffer.bytes = bin_;
        real = bin_ ? bin_->size() : 0;
      } else if (auto uri = b.find("uri"); uri != b.end() && uri->is_string()) {
        const std::optional<GltfDataUri> data =
            parse_gltf_data_uri(uri->get_ref<const std::string&>());
        const std::optional<std::size_t> length = data ? gltf_data_uri_length(*data) : std::nullopt;
        if (!length) return bound_error(where + ".uri is not canonical base64");
        real = *length;
        if (data->base64)
          buffer.base64 = data;
        else
          buffer.bytes = data->payload;
      }
      if (*declared > real)
        return bound_error(where + ".byteLength " + std::to_string(*declared) +
                           " is more than the " + std::to_string(real) + " bytes it holds");
      buffer.length = *declared;
      buffers_.push_back(std::move(buffer));
    }
    return std::nullopt;
  }

  std::optional<Error> read_views() {
    auto views = objects_of(root_, "", "bufferViews");
    if (!views) return views.error();
    for (std::size_t i = 0; i < views->size(); ++i) {
      const json& v = *(*views)[i];
      const std::string where = "bufferViews[" + std::to_string(i) + "]";
      auto buffer = integer(v, where, "buffer", std::nullopt);
      auto offset = integer(v, where, "byteOffset", 0);
      auto length = integer(v, where, "byteLength", std::nullopt, 1);
      auto stride = integer(v, where, "byteStride", 0);
      for (const Result<u64>* r : {&buffer, &offset, &length, &stride})
        if (!*r) return r->error();
      if (*buffer >= buffers_.size()) return bound_error(where + ".buffer names no buffer");
      if (*stride != 0 && (*stride < 4 || *stride > 252))
        return bound_error(where + ".byteStride is not from 4 to 252");
      if (*offset + *length > buffers_[*buffer].length)
        return bound_error(where + " (bytes " + std::to_string(*offset) + " to " +
                           std::to_string(*offset + *length) + ") ends past its buffer's " +
                           std::to_string(buffers_[*buffer].length) + " bytes");
      views_.push_back({*buffer, *offset, *length, *stride});
    }
    return std::nullopt;
  }

  Result<const View*> view_at(const json& object, const std::string& where, bool required) {
    if (!required && !object.contains("bufferView")) return static_cast<const View*>(nullptr);
    auto index = integer(object, where, "bufferView", std::nullopt);
    if (!index) return index.error();
    if (*index >= views_.size()) return bound_error(where + ".bufferView names no bufferView");
    return &views_[*index];
  }

  std::optional<Error> check_accessors() {
    auto accessors = objects_of(root_, "", "accessors");
    if (!accessors) return accessors.error();
    for (std::size_t i = 0; i < accessors->size(); ++i)
      if (auto e = check_accessor(*(*accessors)[i], "accessors[" + std::to_string(i) + "]"))
        return e;
    return std::nullopt;
  }

  std::optional<Error> check_accessor(const json& a, const std::string& where) {
    auto view = view_at(a, where, false);
    auto offset = integer(a, where, "byteOffset", 0);
    auto type = integer(a, where, "componentType", std::nullopt);
    auto count = integer(a, where, "count", std::nullopt, 1);
    if (!view) return view.error();
    for (const Result<u64>* r : {&offset, &type, &count})
      if (!*r) return r->error();
    const u64 components = components_of(a.value("type", json()));
    if (component_bytes(*type) == 0) return bound_error(where + ".componentType is not valid");
    if (components == 0) return bound_error(where + ".type is not SCALAR, VEC2-4 or MAT2-4");
    const u64 element = components * component_bytes(*type);
    if (!*view) {
      unbacked_bytes_ += *count * element;
    } else {
      const u64 stride = (*view)->stride ? (*view)->stride : element;
      if (stride < element)
        return bound_error(where + "'s elements (" + std::to_string(element) +
                           " bytes) are longer than its bufferView's byteStride");
      if (*offset + stride * (*count - 1) + element > (*view)->length)
        return bound_error(where + " ends past its bufferView's " +
                           std::to_string((*view)->length) + " bytes");
    }
    const auto sparse = a.find("sparse");
    if (sparse == a.end()) return std::nullopt;
    if (!sparse->is_object()) return bound_error(where + ".sparse is not an object");
    return check_sparse(*sparse, where + ".sparse", *count, element);
  }

  std::optional<Error> check_sparse(const json& s, const std::string& where, u64 accessor_count,
                                    u64 element) {
    auto count = integer(s, where, "count", std::nullopt, 1);
    if (!count) return count.error();
    if (*count > accessor_count)
      return bound_error(where + ".count is more than the accessor's count");
    const auto indices = s.find("indices"), values = s.find("values");
    if (indices == s.end() || !indices->is_object() || values == s.end() || !values->is_object())
      return bound_error(where + " lacks its indices or values object");
    auto index_view = view_at(*indices, where + ".indices", true);
    auto index_offset = integer(*indices, where + ".indices", "byteOffset", 0);
    auto declared_type = integer(*indices, where + ".indices", "componentType", std::nullopt);
    auto assimp_type = integer(s, where, "componentType", 5123);  // Assimp reads this one
    auto value_view = view_at(*values, where + ".values", true);
    auto value_offset = integer(*values, where + ".values", "byteOffset", 0);
    if (!index_view) return index_view.error();
    if (!value_view) return value_view.error();
    for (const Result<u64>* r : {&index_offset, &declared_type, &assimp_type, &value_offset})
      if (!*r) return r->error();
    if (*value_offset + *count * element > (*value_view)->length)
      return bound_error(where + ".values end past their bufferView's " +
                         std::to_string((*value_view)->length) + " bytes");
    for (const u64 type : {*declared_type, *assimp_type}) {
      if (type != 5121 && type != 5123 && type != 5125)
        return bound_error(where + "'s index componentType is not an unsigned integer type");
      const u64 size = component_bytes(type);
      if (*index_offset + *count * size > (*index_view)->length)
        return bound_error(where + ".indices end past their bufferView's " +
                           std::to_string((*index_view)->length) + " bytes");
      auto bytes = view_bytes(**index_view);
      if (!bytes) return bytes.error();
      for (u64 k = 0; k < *count; ++k) {
        u64 index = 0;
        for (u64 b = size; b-- > 0;)
          index = index << 8 | static_cast<unsigned char>((*bytes)[*index_offset + k * size + b]);
        if (index >= accessor_count)
          return make_error("mesh_index_out_of_range",
                            "the glTF's " + where + " index " + std::to_string(index) +
                                " is past the accessor's " + std::to_string(accessor_count) +
                                " elements");
      }
    }
    return std::nullopt;
  }

  // The bytes of a (checked) bufferView.
  Result<std::string_view> view_bytes(const View& view) {
    Buffer& buffer = buffers_[view.buffer];
    if (!buffer.bytes && buffer.base64) {
      buffer.decoded = gltf_data_uri_bytes(*buffer.base64);
      if (buffer.decoded) buffer.bytes = *buffer.decoded;
    }
    if (!buffer.bytes) return bound_error("buffer " + std::to_string(view.buffer) + " has no data");
    return buffer.bytes->substr(view.offset, view.length);
  }

  std::optional<Error> check_draco() {
    auto meshes = objects_of(root_, "", "meshes");
    if (!meshes) return meshes.error();
    for (std::size_t m = 0; m < meshes->size(); ++m) {
      const std::string where = "meshes[" + std::to_string(m) + "].";
      auto primitives = objects_of(*(*meshes)[m], where, "primitives");
      if (!primitives) return primitives.error();
      for (std::size_t p = 0; p < primitives->size(); ++p) {
        const json& primitive = *(*primitives)[p];
        const auto extensions = primitive.find("extensions");
        if (extensions == primitive.end() || !extensions->is_object()) continue;
        const auto draco = extensions->find("KHR_draco_mesh_compression");
        if (draco == extensions->end() || !draco->is_object()) continue;
        auto view = view_at(
            *draco,
            where + "primitives[" + std::to_string(p) + "].extensions.KHR_draco_mesh_compression",
            true);
        if (!view) return view.error();
      }
    }
    return std::nullopt;
  }

  const json& root_;
  bool glb_;
  std::optional<std::string_view> bin_;
  std::vector<Buffer> buffers_;
  std::vector<View> views_;
  u64 unbacked_bytes_ = 0;
};

}  // namespace

std::optional<Error> check_gltf_accessor_bounds(const json& root, bool glb,
                                                std::optional<std::string_view> bin,
                                                std::size_t input_bytes) {
  return BoundsCheck(root, glb, bin).run(input_bytes);
}

}  // namespace reebdex
