#include "core/drawing/segmentation_ply.h"

#include <sstream>

#include "core/reeb/chart_pieces.h"

namespace reebdex {
namespace {

struct PlyBuilder {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> colours;
  std::vector<std::vector<int>> faces;

  void polygon(const std::vector<Vec3>& points, std::array<int, 3> colour) {
    std::vector<int> face;
    for (const Vec3& p : points) {
      face.push_back(int(vertices.size()));
      vertices.push_back(p);
      colours.push_back(colour);
    }
    faces.push_back(face);
  }

  void octahedron(Vec3 c, double r) {
    const Vec3 axes[6] = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
    const int faces_of[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (const auto& tri : faces_of)
      polygon({c + axes[tri[0]], c + axes[tri[1]], c + axes[tri[2]]}, {255, 255, 255});
  }

  std::string text() const {
    std::ostringstream out;
    out.precision(9);
    out << "ply\nformat ascii 1.0\ncomment reebdex Reeb chart segmentation\n"
        << "element vertex " << vertices.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        << "element face " << faces.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (std::size_t i = 0; i < vertices.size(); ++i)
      out << vertices[i].x << ' ' << vertices[i].y << ' ' << vertices[i].z << ' ' << colours[i][0]
          << ' ' << colours[i][1] << ' ' << colours[i][2] << '\n';
    for (const auto& face : faces) {
      out << face.size();
      for (int v : face) out << ' ' << v;
      out << '\n';
    }
    return out.str();
  }
};

}  // namespace

std::string segmentation_ply(const TriangleMesh& mesh, std::span<const double> f,
                             const ChartPartition& partition, std::span<const int> feature_vertices,
                             double marker_size) {
  PlyBuilder ply;
  for (const ChartPiece& piece : chart_pieces(mesh, f, partition))
    ply.polygon(piece.corners, chart_colour(piece.chart));
  for (int v : feature_vertices) ply.octahedron(mesh.positions[v], marker_size);
  return ply.text();
}

}  // namespace reebdex
