#include "core/reeb/face_charts.h"

#include <algorithm>

namespace reebdex {

std::vector<int> face_charts(const TriangleMesh& mesh, std::span<const double> f,
                             const ChartPartition& partition) {
  std::vector<int> out(mesh.triangles.size(), -1);
  for (int t = 0; t < mesh.triangle_count(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    const double mean = (f[tri[0]] + f[tri[1]] + f[tri[2]]) / 3;
    // Pieces are ordered by f: the first whose upper level is above the mean holds it.
    const int pieces = partition.piece_count(t);
    int k = 0;
    while (k + 1 < pieces && partition.levels[partition.first_level[t] + k] < mean) ++k;
    out[t] = partition.piece_chart[partition.piece_offsets[t] + k];
  }
  return out;
}

}  // namespace reebdex
