// Cleaning step: a vertex lying far outside the rest of the mesh (a stray coordinate, a vertex
// written at a sentinel value) is removed with its faces, before anything else is judged against
// the mesh's size; hole filling then caps the small hole it leaves. Removed rather than refused:
// the rest of the shape is intact, and keeping the vertex would make it a spike that dwarfs the
// shape. Works in the file's units with max-norm distances, which need no squares (no overflow).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/cleaning/cleaning_steps.h"

namespace reebdex {
namespace {

// Fewer referenced vertices than this are never judged: on a coarse mesh every vertex is a part of
// the shape (a tetrahedron's apex cannot be told from a stray vertex).
constexpr int kMinVertices = 100;
// The robust radius is this quantile of the vertices' distances from the per-axis median: up to
// 10 % of the vertices can be strays without moving it.
constexpr double kRadiusQuantile = 0.9;
// A candidate lies farther than this many robust radii from the centre ...
constexpr double kFarRadii = 100;
// ... and every face at it is a needle pointing at it: the edge opposite the vertex at most this
// fraction of the face's two edges at it. A box corner of a CAD mesh whose vertices crowd into a
// tiny detail elsewhere is far too, but it has box faces spanning the box.
constexpr double kNeedleRatio = 0.01;

double max_norm(Vec3 a) {
  return std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z)});
}

double median(std::vector<double> values) {
  auto middle = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

std::vector<int> referenced_vertices(const CleaningState& state) {
  std::vector<char> used(state.positions.size(), 0);
  for (const Triangle& t : state.triangles)
    for (int v : t) used[v] = 1;
  std::vector<int> out;
  for (int v = 0; v < static_cast<int>(used.size()); ++v)
    if (used[v]) out.push_back(v);
  return out;
}

}  // namespace

void remove_outlier_vertices(CleaningState& state) {
  const std::vector<int> vertices = referenced_vertices(state);
  if (static_cast<int>(vertices.size()) < kMinVertices) return;
  const std::vector<Vec3>& p = state.positions;
  std::vector<double> xs, ys, zs;
  for (int v : vertices) {
    xs.push_back(p[v].x);
    ys.push_back(p[v].y);
    zs.push_back(p[v].z);
  }
  const Vec3 centre{median(std::move(xs)), median(std::move(ys)), median(std::move(zs))};
  std::vector<double> distance(p.size(), 0), distances;
  for (int v : vertices) distances.push_back(distance[v] = max_norm(p[v] - centre));
  auto at =
      distances.begin() + static_cast<std::ptrdiff_t>(kRadiusQuantile * (distances.size() - 1));
  std::nth_element(distances.begin(), at, distances.end());
  const double radius = *at;
  if (!(radius > 0)) return;

  // 1: a far vertex whose faces are all needles at it so far; 0: not an outlier.
  std::vector<char> outlier(p.size(), 0);
  for (int v : vertices) outlier[v] = distance[v] > kFarRadii * radius;
  for (const Triangle& t : state.triangles)
    for (int k = 0; k < 3; ++k) {
      const int v = t[k], a = t[(k + 1) % 3], b = t[(k + 2) % 3];
      if (!outlier[v]) continue;
      const double base = max_norm(p[a] - p[b]);
      const double side = std::min(max_norm(p[a] - p[v]), max_norm(p[b] - p[v]));
      if (!(base <= kNeedleRatio * side)) outlier[v] = 0;
    }
  std::vector<int> removed;
  for (int v : vertices)
    if (outlier[v]) removed.push_back(v);
  if (removed.empty()) return;
  const std::size_t before = state.triangles.size();
  state.keep_triangles([&](std::size_t i) {
    const Triangle& t = state.triangles[i];
    return !outlier[t[0]] && !outlier[t[1]] && !outlier[t[2]];
  });
  const int n = static_cast<int>(removed.size());
  std::string named = n == 1 ? "vertex " : "vertices ";
  for (int i = 0; i < std::min(n, 3); ++i) named += (i ? ", " : "") + std::to_string(removed[i]);
  if (n > 3) named += ", ...";
  double farthest = 0;
  for (int v : removed) farthest = std::max(farthest, distance[v]);
  state.record("removed_outlier_vertices", n,
               "removed " + std::string(n == 1 ? "1 vertex" : std::to_string(n) + " vertices") +
                   " lying far outside the rest of the mesh (" + named +
                   (n == 1 ? ", " : "; the farthest ") + format_number(farthest / radius) +
                   " robust radii from the median centre) and their " +
                   std::to_string(before - state.triangles.size()) + " faces");
}

}  // namespace reebdex
