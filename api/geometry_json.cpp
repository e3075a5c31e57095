#include "api/geometry_json.h"

#include <vector>

#include "core/face_charts.h"

namespace reebdex {

nlohmann::json geometry_to_json(const MeshAnalysis& analysis) {
  const TriangleMesh& mesh = analysis.clean.mesh;
  const ShapeSignature& s = analysis.signature;
  std::vector<float> positions;
  positions.reserve(mesh.positions.size() * 3);
  for (const Vec3& p : mesh.positions)
    positions.insert(positions.end(), {float(p.x), float(p.y), float(p.z)});
  std::vector<int> triangles;
  triangles.reserve(mesh.triangles.size() * 3);
  for (const Triangle& t : mesh.triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  std::vector<std::string> types;
  for (const ReebChart& c : s.charts) types.emplace_back(chart_type_name(c.type));
  return {{"positions", positions},
          {"triangles", triangles},
          {"face_charts", face_charts(mesh, s.f, s.partition)},
          {"chart_types", types}};
}

}  // namespace reebdex
