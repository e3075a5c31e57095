#include "core/mesh/edge_table.h"

#include <algorithm>

namespace reebdex {

// Half-edges are bucketed by their lower vertex (a counting sort), then sorted within each bucket
// by the higher one: linear time for meshes of bounded degree, no hash table.
void EdgeTable::rebuild(const std::vector<Triangle>& triangles, int vertex_count) {
  const int half_edge_count = 3 * static_cast<int>(triangles.size());
  offsets_.assign(vertex_count + 1, 0);
  for (const Triangle& t : triangles)
    for (int i = 0; i < 3; ++i) ++offsets_[std::min(t[i], t[(i + 1) % 3]) + 1];
  for (int v = 0; v < vertex_count; ++v) offsets_[v + 1] += offsets_[v];
  bucket_.resize(half_edge_count);
  fill_.assign(offsets_.begin(), offsets_.end() - 1);
  for (int h = 0; h < half_edge_count; ++h)
    bucket_[fill_[std::min(half_edge_from(triangles, h), half_edge_to(triangles, h))]++] = h;
  opposite_.assign(half_edge_count, -1);
  boundary_.clear();
  overshared_ = {};
  edge_count_ = 0;
  for (int v = 0; v < vertex_count; ++v) {
    // (higher vertex, half-edge) packed so that one integer comparison sorts them.
    sorted_.clear();
    for (int k = offsets_[v]; k < offsets_[v + 1]; ++k) {
      int h = bucket_[k];
      int high = std::max(half_edge_from(triangles, h), half_edge_to(triangles, h));
      sorted_.push_back(std::uint64_t(high) << 32 | std::uint32_t(h));
    }
    std::sort(sorted_.begin(), sorted_.end());
    const std::uint64_t* begin = sorted_.data();
    const std::uint64_t* end = begin + sorted_.size();
    while (begin != end) {  // one run of equal higher vertices is one edge
      const std::uint64_t* run_end = begin + 1;
      while (run_end != end && (*run_end >> 32) == (*begin >> 32)) ++run_end;
      add_edge(v, static_cast<int>(*begin >> 32), begin, run_end);
      begin = run_end;
    }
  }
}

void EdgeTable::add_edge(int a, int b, const std::uint64_t* begin, const std::uint64_t* end) {
  ++edge_count_;
  const auto half_edge = [](std::uint64_t entry) { return static_cast<int>(entry & 0xffffffffu); };
  const int faces = static_cast<int>(end - begin);
  if (faces == 1) {
    boundary_.push_back(half_edge(begin[0]));
  } else if (faces == 2) {
    opposite_[half_edge(begin[0])] = half_edge(begin[1]);
    opposite_[half_edge(begin[1])] = half_edge(begin[0]);
  } else if (overshared_.edges++ == 0) {
    overshared_.a = a, overshared_.b = b, overshared_.face_count = faces;
  }
}

}  // namespace reebdex
