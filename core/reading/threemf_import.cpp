#include "core/reading/threemf_import.h"

#include <Model/COM/NMR_DLLInterfaces.h>

#include <array>
#include <cstdint>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "core/reading/mesh_readers.h"
#include "core/reading/placed_geometry_bound.h"

namespace reebdex {
namespace {

using namespace NMR;

// x' = M x + t, as 3MF writes it: three rows of (3 columns, translation).
using Affine = std::array<std::array<double, 4>, 3>;

Affine to_affine(const MODELTRANSFORM& t) {
  Affine a{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) a[r][c] = t.m_fFields[r][c];
  return a;
}

// `outer` after `inner`: a component's transform inside its parent's.
Affine compose(const Affine& outer, const Affine& inner) {
  Affine out{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      double v = c == 3 ? outer[r][3] : 0;
      for (int k = 0; k < 3; ++k) v += outer[r][k] * inner[k][c];
      out[r][c] = v;
    }
  }
  return out;
}

// lib3mf's handles are released by lib3mf_release.
// (A handle is a PLib3MFBase*: lib3mf's types are all void*, passed by pointer.)
struct Released {
  void operator()(PLib3MFBase* handle) const {
    if (handle) lib3mf_release(handle);
  }
};
using Handle = std::unique_ptr<PLib3MFBase, Released>;

class Collector {
 public:
  Collector(std::size_t max_vertices, std::size_t max_faces, std::size_t input_bytes)
      : max_vertices_(max_vertices), max_faces_(max_faces), input_bytes_(input_bytes) {}

  std::optional<Error> add_object(PLib3MFBase* object, const Affine& transform, int depth) {
    if (depth > 32) return make_error("mesh_parse_error", "the 3MF components nest deeper than 32");
    // Components may name one object many times at each of the 32 levels: a few kB of them are
    // 2^32 visits of objects without triangles, which the placed-geometry bound never sees
    // (lib3mf's own validation walks such a tree once while reading, not bounded here: the CPU
    // limit is). Legitimate trees visit a few objects per mesh placed.
    if (++visits_ > kVisitsPerPlacedTriangle * placed_triangle_bound(input_bytes_))
      return make_error("mesh_expansion_limit", "the 3MF's components visit objects more than " +
                                                    std::to_string(visits_ - 1) +
                                                    " times for a file of " +
                                                    std::to_string(input_bytes_) + " bytes");
    BOOL is_mesh = false, is_components = false;
    lib3mf_object_ismeshobject(object, &is_mesh);
    lib3mf_object_iscomponentsobject(object, &is_components);
    if (is_mesh) return add_mesh(object, transform);
    if (!is_components) return std::nullopt;
    DWORD count = 0;
    if (lib3mf_componentsobject_getcomponentcount(object, &count) != LIB3MF_OK) return std::nullopt;
    for (DWORD i = 0; i < count; ++i) {
      PLib3MFBase* raw = nullptr;
      if (lib3mf_componentsobject_getcomponent(object, i, &raw) != LIB3MF_OK) continue;
      Handle component(raw);
      PLib3MFBase* raw_object = nullptr;
      MODELTRANSFORM t{};
      if (lib3mf_component_getobjectresource(component.get(), &raw_object) != LIB3MF_OK) continue;
      Handle inner(raw_object);
      lib3mf_component_gettransform(component.get(), &t);
      if (auto error = add_object(inner.get(), compose(transform, to_affine(t)), depth + 1))
        return error;
    }
    return std::nullopt;
  }

  AssetGeometry take() { return std::move(geometry_); }

 private:
  std::optional<Error> add_mesh(PLib3MFBase* mesh, const Affine& t) {
    DWORD vertices = 0, triangles = 0;
    lib3mf_meshobject_getvertexcount(mesh, &vertices);
    lib3mf_meshobject_gettrianglecount(mesh, &triangles);
    if (triangles == 0) return std::nullopt;
    const std::uint64_t total_vertices = geometry_.positions.size() / 3 + vertices;
    const std::uint64_t total_triangles = geometry_.triangles.size() / 3 + triangles;
    if (total_vertices > max_vertices_)
      return too_many_vertices_error(total_vertices, max_vertices_);
    if (total_triangles > max_faces_) return too_many_faces_error(total_triangles, max_faces_);
    if (auto error = check_placed_geometry(total_vertices, total_triangles, input_bytes_))
      return error;
    std::vector<MODELMESHVERTEX> v(vertices);
    std::vector<MODELMESHTRIANGLE> f(triangles);
    DWORD got = 0;
    if (lib3mf_meshobject_getvertices(mesh, v.data(), vertices, &got) != LIB3MF_OK ||
        lib3mf_meshobject_gettriangleindices(mesh, f.data(), triangles, &got) != LIB3MF_OK)
      return make_error("mesh_parse_error", "lib3mf could not give a mesh object's data");
    const auto base = std::uint32_t(geometry_.positions.size() / 3);
    for (const MODELMESHVERTEX& p : v) {
      const double x = p.m_fPosition[0], y = p.m_fPosition[1], z = p.m_fPosition[2];
      for (int r = 0; r < 3; ++r)
        geometry_.positions.push_back(t[r][0] * x + t[r][1] * y + t[r][2] * z + t[r][3]);
    }
    for (const MODELMESHTRIANGLE& tri : f)
      for (DWORD i : tri.m_nIndices) geometry_.triangles.push_back(base + i);
    return std::nullopt;
  }

  static constexpr std::uint64_t kVisitsPerPlacedTriangle = 4;
  std::size_t max_vertices_, max_faces_, input_bytes_;
  std::uint64_t visits_ = 0;
  AssetGeometry geometry_;
};

}  // namespace

Result<AssetGeometry> import_3mf(std::string_view bytes, std::size_t max_vertices,
                                 std::size_t max_faces) {
  try {
    PLib3MFBase* raw_model = nullptr;
    if (lib3mf_createmodel(&raw_model) != LIB3MF_OK)
      return make_error("mesh_reader_limit", "lib3mf could not start");
    Handle model(raw_model);
    PLib3MFBase* raw_reader = nullptr;
    if (lib3mf_model_queryreader(model.get(), "3mf", &raw_reader) != LIB3MF_OK)
      return make_error("mesh_parse_error", "lib3mf has no 3MF reader");
    Handle reader(raw_reader);
    std::vector<BYTE> buffer(bytes.begin(), bytes.end());
    const LIB3MFRESULT read =
        lib3mf_reader_readfrombuffer(reader.get(), buffer.data(), buffer.size());
    if (read != LIB3MF_OK)
      return make_error("mesh_parse_error", "the file could not be read as 3mf (lib3mf error " +
                                                std::to_string(read) + ")");
    PLib3MFBase* raw_items = nullptr;
    if (lib3mf_model_getbuilditems(model.get(), &raw_items) != LIB3MF_OK)
      return make_error("mesh_parse_error", "the 3MF file has no build items");
    Handle items(raw_items);
    Collector collector(max_vertices, max_faces, bytes.size());
    BOOL has_next = false;
    while (lib3mf_builditemiterator_movenext(items.get(), &has_next) == LIB3MF_OK && has_next) {
      PLib3MFBase* raw_item = nullptr;
      if (lib3mf_builditemiterator_getcurrent(items.get(), &raw_item) != LIB3MF_OK) continue;
      Handle item(raw_item);
      PLib3MFBase* raw_object = nullptr;
      if (lib3mf_builditem_getobjectresource(item.get(), &raw_object) != LIB3MF_OK) continue;
      Handle object(raw_object);
      MODELTRANSFORM t{};
      lib3mf_builditem_getobjecttransform(item.get(), &t);
      if (auto error = collector.add_object(object.get(), to_affine(t), 0)) return *error;
    }
    AssetGeometry geometry = collector.take();
    if (geometry.triangles.empty()) return empty_error("the 3MF file has no triangles");
    return geometry;
  } catch (const std::bad_alloc&) {
    return make_error("mesh_reader_limit",
                      "the file could not be read within the reader's memory limit");
  }
}

}  // namespace reebdex
