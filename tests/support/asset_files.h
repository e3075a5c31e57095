// glTF, GLB and 3MF files written by the tests themselves (the JSON, the binary buffer, a zip),
// so that what a reader must find in them is known exactly.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex::testing {

// One glTF primitive: float positions and (if not empty) 32-bit indices, in a mode (0 points,
// 1 lines, 4 triangles, 5 strip, 6 fan).
struct GltfPrimitive {
  std::vector<Vec3> positions;
  std::vector<unsigned> indices;
  int mode = 4;
};

// A scene of one node holding one mesh of these primitives, the node translated and scaled.
struct GltfScene {
  std::vector<GltfPrimitive> primitives;
  Vec3 translation{0, 0, 0};
  Vec3 scale{1, 1, 1};
};

// The buffer's bytes and the JSON (without "buffers"[0]."uri") of a scene.
struct GltfParts {
  std::string json_without_uri;  // a JSON object; buffers[0] has byteLength only
  std::string buffer;
};
GltfParts gltf_parts(const GltfScene& scene);
// A .gltf whose buffer is a data: URI (`uri` empty) or the file `uri`.
std::string gltf_text(const GltfScene& scene, const std::string& uri = "");
std::string glb_bytes(const GltfScene& scene);
// A GLB of a JSON chunk and a binary chunk (each padded to 4 bytes as the format asks).
std::string glb_container(std::string json_chunk, std::string bin);

// A 530-byte .gltf whose sparse accessor announces 400,000,000 positions: Assimp 5.2 allocates
// them (4.8 GB) before it reads the one value, past the reader child's memory limit.
std::string gltf_with_huge_sparse_accessor();

// A zip of the entries, stored (uncompressed), with zlib's crc32.
std::string stored_zip(const std::vector<std::pair<std::string, std::string>>& entries);

// A 3MF package of the meshes, one object each, every object a build item; the last item gets
// `last_item_attributes` (a transform="..." say).
std::string threemf_bytes(const std::vector<TriangleMesh>& objects,
                          const std::string& last_item_attributes = "");
// A 3MF package (content types, relationships) holding `model` as its 3D/3dmodel.model.
std::string threemf_package(const std::string& model);
// A 3MF object whose components name the one below twice, `levels` deep, over a mesh without
// triangles: 2^levels visits that place nothing. (lib3mf's own validation while reading walks the
// tree too, in about 1 s at 24 levels but past any limit at 32.)
std::string threemf_component_tree(int levels);

}  // namespace reebdex::testing
