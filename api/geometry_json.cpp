#include "api/geometry_json.h"

#include <string>
#include <vector>

#include "core/reeb/face_charts.h"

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

std::optional<Error> add_geometry(nlohmann::json& out, const MeshAnalysis& analysis,
                                  std::size_t max_triangles) {
  const std::size_t triangles = analysis.clean.mesh.triangles.size();
  if (triangles > max_triangles)
    return make_error("geometry_too_large",
                      "the analysed mesh has " + std::to_string(triangles) +
                          " triangles, more than the " + std::to_string(max_triangles) +
                          " that ?geometry=1 sends; retry without geometry=1");
  out["geometry"] = geometry_to_json(analysis);
  return std::nullopt;
}

}  // namespace reebdex
