#include "core/segmentation_ply.h"

#include <cmath>
#include <sstream>

namespace reebdex {
namespace {

struct Corner {
  Vec3 p;
  double f;
};

// Keeps the part of a convex polygon where sign * (f - level) >= 0.
std::vector<Corner> clip(const std::vector<Corner>& polygon, double level, double sign) {
  std::vector<Corner> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Corner& a = polygon[i];
    const Corner& b = polygon[(i + 1) % polygon.size()];
    const double da = sign * (a.f - level), db = sign * (b.f - level);
    if (da >= 0) out.push_back(a);
    if ((da < 0) != (db < 0)) {
      const double t = da / (da - db);
      out.push_back({lerp(a.p, b.p, t), level});
    }
  }
  return out;
}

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

std::array<int, 3> chart_colour(int chart) {
  const double hue = std::fmod(chart * 0.618033988749895, 1.0) * 6;
  const double s = 0.65, v = 0.9;
  const int sector = int(hue);
  const double frac = hue - sector;
  const double p = v * (1 - s), q = v * (1 - s * frac), t = v * (1 - s * (1 - frac));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  const auto& c = rgb[sector % 6];
  return {int(c[0] * 255), int(c[1] * 255), int(c[2] * 255)};
}

std::string segmentation_ply(const TriangleMesh& mesh, std::span<const double> f,
                             const ChartPartition& partition, std::span<const int> feature_vertices,
                             double marker_size) {
  PlyBuilder ply;
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    std::vector<Corner> triangle;
    double low = INFINITY, high = -INFINITY;
    for (int v : mesh.triangles[t]) {
      triangle.push_back({mesh.positions[v], f[v]});
      low = std::min(low, f[v]), high = std::max(high, f[v]);
    }
    for (int k = 0; k < partition.piece_count(t); ++k) {
      std::vector<Corner> piece = triangle;
      if (k > 0) piece = clip(piece, partition.piece_low(t, k, low), +1);
      if (k + 1 < partition.piece_count(t))
        piece = clip(piece, partition.piece_high(t, k, high), -1);
      if (piece.size() < 3) continue;
      std::vector<Vec3> points;
      for (const Corner& c : piece) points.push_back(c.p);
      ply.polygon(points, chart_colour(partition.piece_chart[partition.piece_offsets[t] + k]));
    }
  }
  for (int v : feature_vertices) ply.octahedron(mesh.positions[v], marker_size);
  return ply.text();
}

}  // namespace reebdex
