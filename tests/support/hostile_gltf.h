// glTF and GLB files built to attack the readers: buffers naming files on the
// machine, accessors outside their buffers, one mesh placed thousands of times. Built from a
// known triangle, so that a read that should have been refused would succeed visibly.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace reebdex::testing {

// The triangle's buffer: three float positions (36 bytes), (0,0,0), (1,0,0), (0,1,0).
std::string triangle_buffer();
// The .gltf JSON of that triangle, its buffer a data: URI.
nlohmann::json triangle_gltf();
// A .gltf whose one buffer is `uri` (which, if opened, holds the triangle's buffer).
std::string gltf_naming(const std::string& uri);
// A GLB whose BIN chunk is buffer 0 (unused) and whose triangle is in buffer 1, `uri`.
std::string glb_naming(const std::string& uri);
// A GLB of one mesh (a fan of `vertices` vertices) placed by `instances` nodes.
std::string glb_instancing(int vertices, int instances);

}  // namespace reebdex::testing
