// First cleaning steps, on the raw polygons: merge vertices at exactly the same position (STL
// repeats every vertex per triangle), fan-triangulate polygons, drop degenerate and duplicate
// triangles.
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "core/base/index_deduplicator.h"
#include "core/cleaning/cleaning_steps.h"
#include "core/mesh/position_hash.h"

namespace reebdex {
namespace {

Triangle sorted(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

// For every vertex the lowest-numbered referenced vertex at the same position (itself if none).
// Whether a merge stays is decided by vertex splitting, which also records it.
std::vector<int> merge_vertices(const PolygonSoup& soup, CleaningState& state,
                                const AnalysisDeadline& deadline) {
  const int n = static_cast<int>(soup.positions.size());
  std::vector<char> referenced(n, 0);
  for (const auto& face : soup.faces)
    for (std::int64_t v : face) referenced[v] = 1;
  std::vector<int> representative(n);
  const std::vector<Vec3>& p = soup.positions;
  IndexDeduplicator first_at(
      n, [&](int v) { return position_hash(p[v]); },
      [&](int a, int b) { return same_position(p[a], p[b]); });
  int unreferenced = 0;
  DeadlineTicker ticker(deadline);
  for (int v = 0; v < n; ++v) {
    if (ticker.tick()) break;  // the caller checks the deadline
    representative[v] = v;
    if (!referenced[v]) {
      ++unreferenced;
      continue;
    }
    representative[v] = first_at.find_or_insert(v);
  }
  state.record("dropped_unreferenced_vertices", unreferenced,
               "dropped " + std::to_string(unreferenced) + " vertices used by no face");
  return representative;
}

bool representative_changes(const std::vector<int>& representative) {
  for (std::size_t v = 0; v < representative.size(); ++v)
    if (representative[v] != static_cast<int>(v)) return true;
  return false;
}

// Within rounding of zero: the cross product of two edges is exact to a few units of 1e-16 of
// their lengths' product, so an area below 1e-14 × the longest edge squared is noise.
bool has_no_area(Vec3 a, Vec3 b, Vec3 c) {
  const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
  return !(triangle_area(a, b, c) > 1e-14 * longest * longest);
}

}  // namespace

void merge_and_triangulate(const PolygonSoup& soup, CleaningState& state,
                           const AnalysisDeadline& deadline) {
  state.positions = soup.positions;
  std::vector<int> representative = merge_vertices(soup, state, deadline);
  if (deadline.passed()) return;
  int polygons = 0, too_small = 0;
  const bool merged = representative_changes(representative);
  state.triangles.reserve(soup.faces.size());
  if (merged) state.sources.reserve(soup.faces.size());
  for (const auto& face : soup.faces) {
    if (face.size() < 3) {
      ++too_small;
      continue;
    }
    polygons += face.size() > 3 ? 1 : 0;
    for (std::size_t i = 1; i + 1 < face.size(); ++i) {
      Triangle source = {static_cast<int>(face[0]), static_cast<int>(face[i]),
                         static_cast<int>(face[i + 1])};
      if (merged) state.sources.push_back(source);
      state.triangles.push_back(
          {representative[source[0]], representative[source[1]], representative[source[2]]});
    }
  }
  state.record("triangulated_polygons", polygons,
               "split " + std::to_string(polygons) + " polygons into triangle fans");
  state.record("dropped_degenerate_faces", too_small,
               "dropped " + std::to_string(too_small) + " faces with fewer than 3 vertices");
}

// A repeated vertex or an area within rounding of zero, judged on the face alone: against the
// whole mesh's size, one far vertex would make every other face "degenerate".
void drop_degenerate_faces(CleaningState& state) {
  std::size_t before = state.triangles.size();
  state.keep_triangles([&](std::size_t i) {
    const Triangle& t = state.triangles[i];
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return false;
    return !has_no_area(state.positions[t[0]], state.positions[t[1]], state.positions[t[2]]);
  });
  int dropped = static_cast<int>(before - state.triangles.size());
  // One repair for both kinds of degeneracy (faces with < 3 vertices were counted before).
  auto previous = std::find_if(state.repairs.begin(), state.repairs.end(), [](const Repair& r) {
    return r.kind == "dropped_degenerate_faces";
  });
  if (previous != state.repairs.end()) {
    previous->count += dropped;
    previous->message = "dropped " + std::to_string(previous->count) +
                        " degenerate faces (fewer than 3 distinct vertices or zero area)";
  } else {
    state.record("dropped_degenerate_faces", dropped,
                 "dropped " + std::to_string(dropped) +
                     " degenerate triangles (a repeated vertex or zero area)");
  }
}

// Same vertex set as an earlier triangle, whatever the orientation: the first one stays.
void drop_duplicate_faces(CleaningState& state, const AnalysisDeadline& deadline) {
  const std::vector<Triangle>& triangles = state.triangles;
  IndexDeduplicator first_with(
      triangles.size(),
      [&](int t) {
        const Triangle k = sorted(triangles[t]);
        return mix_hash((std::uint64_t(std::uint32_t(k[0])) << 32 | std::uint32_t(k[1])) ^
                        mix_hash(std::uint32_t(k[2])));
      },
      [&](int a, int b) { return sorted(triangles[a]) == sorted(triangles[b]); });
  // Decided before anything moves: the table refers to triangles by index.
  std::vector<char> first(triangles.size());
  DeadlineTicker ticker(deadline);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (ticker.tick()) return;  // the caller checks the deadline
    first[t] = first_with.find_or_insert(static_cast<int>(t)) == static_cast<int>(t);
  }
  const std::size_t before = triangles.size();
  state.keep_triangles([&](std::size_t t) { return first[t] != 0; });
  int dropped = static_cast<int>(before - state.triangles.size());
  state.record("dropped_duplicate_faces", dropped,
               "dropped " + std::to_string(dropped) + " faces repeating another's vertices");
}

}  // namespace reebdex
