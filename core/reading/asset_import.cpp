#include "core/reading/asset_import.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <assimp/Importer.hpp>
#include <new>
#include <string>
#include <utility>

#include "core/reading/assimp_importer_choice.h"
#include "core/reading/gltf_reordering.h"
#include "core/reading/mesh_readers.h"
#include "core/reading/no_file_io_system.h"
#include "core/reading/placed_geometry_bound.h"
#include "core/reading/threemf_import.h"

namespace reebdex {
namespace {

using Matrix = std::array<double, 16>;  // row-major, as aiMatrix4x4

Matrix to_matrix(const aiMatrix4x4& m) {
  return {m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4,
          m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4};
}

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix out{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < 4; ++k) out[r * 4 + c] += a[r * 4 + k] * b[k * 4 + c];
  return out;
}

// A mesh as a node places it: the mesh and the node's transform to the root.
struct Placement {
  const aiMesh* mesh;
  Matrix transform;
};

// Every (mesh, transform) the node tree places, parents' transforms applied first; iterative
// and capped, since a hostile file may describe an enormous tree.
Result<std::vector<Placement>> place_meshes(const aiScene& scene) {
  std::vector<Placement> placements;
  constexpr Matrix identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  if (!scene.mRootNode) {
    for (unsigned i = 0; i < scene.mNumMeshes; ++i)
      if (scene.mMeshes[i]) placements.push_back({scene.mMeshes[i], identity});
    return placements;
  }
  std::vector<std::pair<const aiNode*, Matrix>> stack{
      {scene.mRootNode, to_matrix(scene.mRootNode->mTransformation)}};
  std::size_t visited = 0;
  while (!stack.empty()) {
    auto [node, transform] = stack.back();
    stack.pop_back();
    if (++visited > 10'000'000)
      return make_error("mesh_too_many_faces", "the scene has more than 10,000,000 nodes");
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const unsigned m = node->mMeshes[i];
      if (m < scene.mNumMeshes && scene.mMeshes[m])
        placements.push_back({scene.mMeshes[m], transform});
    }
    for (unsigned i = node->mNumChildren; i-- > 0;) {
      const aiNode* child = node->mChildren[i];
      if (child) stack.push_back({child, multiply(transform, to_matrix(child->mTransformation))});
    }
  }
  return placements;
}

std::uint64_t triangles_of(const aiFace& face) {
  return face.mNumIndices >= 3 ? face.mNumIndices - 2 : 0;
}

Result<AssetGeometry> collect(const std::vector<Placement>& placements, std::size_t max_vertices,
                              std::size_t max_faces, std::size_t input_bytes) {
  AssetGeometry out;
  std::uint64_t vertices = 0, triangles = 0;
  for (const Placement& p : placements) {
    std::uint64_t mesh_triangles = 0;
    for (unsigned f = 0; f < p.mesh->mNumFaces; ++f) {
      const aiFace& face = p.mesh->mFaces[f];
      mesh_triangles += triangles_of(face);
      out.points += face.mNumIndices == 1;
      out.lines += face.mNumIndices == 2;
    }
    if (mesh_triangles == 0) continue;  // a mesh of points or lines: its vertices are left out too
    vertices += p.mesh->mNumVertices;
    triangles += mesh_triangles;
  }
  if (vertices > max_vertices) return too_many_vertices_error(vertices, max_vertices);
  if (triangles > max_faces) return too_many_faces_error(triangles, max_faces);
  if (auto error = check_placed_geometry(vertices, triangles, input_bytes)) return *error;
  if (triangles == 0) {
    if (out.points + out.lines == 0) return empty_error("the file has no meshes");
    return make_error("mesh_no_faces", "the file has " + std::to_string(out.points) +
                                           " points and " + std::to_string(out.lines) +
                                           " line segments but no triangles");
  }
  out.positions.reserve(3 * vertices);
  out.triangles.reserve(3 * triangles);
  for (const Placement& p : placements) {
    const aiMesh& mesh = *p.mesh;
    std::uint64_t mesh_triangles = 0;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) mesh_triangles += triangles_of(mesh.mFaces[f]);
    if (mesh_triangles == 0 || !mesh.mVertices) continue;
    const auto base = std::uint32_t(out.positions.size() / 3);
    const Matrix& t = p.transform;
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const double x = mesh.mVertices[v].x, y = mesh.mVertices[v].y, z = mesh.mVertices[v].z;
      out.positions.push_back(t[0] * x + t[1] * y + t[2] * z + t[3]);
      out.positions.push_back(t[4] * x + t[5] * y + t[6] * z + t[7]);
      out.positions.push_back(t[8] * x + t[9] * y + t[10] * z + t[11]);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      // Triangulate has run; a polygon it left (none expected) is taken as a fan.
      for (unsigned k = 2; k < face.mNumIndices; ++k) {
        out.triangles.push_back(base + face.mIndices[0]);
        out.triangles.push_back(base + face.mIndices[k - 1]);
        out.triangles.push_back(base + face.mIndices[k]);
      }
    }
  }
  return out;
}

Error memory_limit_error() {
  return make_error("mesh_reader_limit",
                    "the file could not be read within the reader's memory limit");
}

}  // namespace

Result<AssetGeometry> import_asset(std::string_view bytes, MeshFormat format,
                                   std::size_t max_vertices, std::size_t max_faces) {
  if (format == MeshFormat::threemf) return import_3mf(bytes, max_vertices, max_faces);
  const std::size_t input_bytes = bytes.size();
  try {
    Assimp::Importer importer;                  // one per read: no state shared between reads
    importer.SetIOHandler(new NoFileIOSystem);  // owned by the importer; opens no file at all
    if (auto error = keep_only_importer_of(importer, format)) return *error;
    // The format's name is Assimp's extension hint. Triangulate turns polygons (and what strips and
    // fans became) into triangles; points and lines stay faces of one and two indices, counted and
    // left out.
    std::string reordered;
    if (format == MeshFormat::gltf) reordered = gltf_with_asset_first(bytes);
    if (format == MeshFormat::glb) reordered = glb_with_asset_first(bytes);
    if (!reordered.empty()) bytes = reordered;
    const aiScene* scene = importer.ReadFileFromMemory(
        bytes.data(), bytes.size(), aiProcess_Triangulate, mesh_format_name(format));
    if (!scene) {
      std::string why = importer.GetErrorString();
      if (why.find("bad_alloc") != std::string::npos) return memory_limit_error();
      return make_error("mesh_parse_error", std::string("the file could not be read as ") +
                                                mesh_format_name(format) + ": " +
                                                (why.empty() ? "unknown error" : why));
    }
    auto placements = place_meshes(*scene);
    if (!placements) return placements.error();
    return collect(*placements, max_vertices, max_faces, input_bytes);
  } catch (const std::bad_alloc&) {
    return memory_limit_error();
  }
}

}  // namespace reebdex
