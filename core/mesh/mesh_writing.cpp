#include "core/mesh/mesh_writing.h"

#include <cstdio>
#include <unordered_map>

namespace reebdex {

std::string off_text(const TriangleMesh& mesh) {
  std::string out = "OFF\n" + std::to_string(mesh.vertex_count()) + " " +
                    std::to_string(mesh.triangle_count()) + " 0\n";
  char line[128];
  for (const Vec3& p : mesh.positions) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
    out += line;
  }
  for (const Triangle& t : mesh.triangles) {
    std::snprintf(line, sizeof line, "3 %d %d %d\n", t[0], t[1], t[2]);
    out += line;
  }
  return out;
}

TriangleMesh midpoint_subdivision(const TriangleMesh& mesh) {
  TriangleMesh out;
  out.positions = mesh.positions;
  std::unordered_map<std::uint64_t, int> midpoint;
  auto middle = [&](int a, int b) {
    const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::uint32_t(std::max(a, b));
    auto [it, added] = midpoint.try_emplace(key, out.vertex_count());
    if (added) out.positions.push_back(lerp(mesh.positions[a], mesh.positions[b], 0.5));
    return it->second;
  };
  for (const Triangle& t : mesh.triangles) {
    const int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
    out.triangles.push_back({t[0], ab, ca});
    out.triangles.push_back({t[1], bc, ab});
    out.triangles.push_back({t[2], ca, bc});
    out.triangles.push_back({ab, bc, ca});
  }
  return out;
}

}  // namespace reebdex
