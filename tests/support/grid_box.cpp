#include "support/grid_box.h"

#include <array>

namespace reebdex::shapes {

TriangleMesh grid_box(const std::vector<double>& xs, const std::vector<double>& ys,
                      const std::vector<double>& zs) {
  const std::array<int, 3> n = {int(xs.size()), int(ys.size()), int(zs.size())};
  TriangleMesh mesh;
  std::vector<int> id(std::size_t(n[0]) * n[1] * n[2], -1);
  auto vertex = [&](std::array<int, 3> g) {
    int& v = id[(std::size_t(g[2]) * n[1] + g[1]) * n[0] + g[0]];
    if (v < 0) {
      v = mesh.vertex_count();
      mesh.positions.push_back({xs[g[0]], ys[g[1]], zs[g[2]]});
    }
    return v;
  };
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;  // b × c points along +a
    for (int side : {0, n[a] - 1}) {
      for (int u = 0; u + 1 < n[b]; ++u)
        for (int w = 0; w + 1 < n[c]; ++w) {
          auto at = [&](int du, int dw) {
            std::array<int, 3> g{};
            g[a] = side, g[b] = u + du, g[c] = w + dw;
            return vertex(g);
          };
          const int q0 = at(0, 0), q1 = at(1, 0), q2 = at(1, 1), q3 = at(0, 1);
          if (side > 0) {
            mesh.triangles.push_back({q0, q1, q2});
            mesh.triangles.push_back({q0, q2, q3});
          } else {
            mesh.triangles.push_back({q0, q2, q1});
            mesh.triangles.push_back({q0, q3, q2});
          }
        }
    }
  }
  return mesh;
}

}  // namespace reebdex::shapes
