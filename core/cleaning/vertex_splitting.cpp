// Cleaning step: a vertex whose faces form several fans (surfaces touching at a point) gets one
// vertex per fan, so that every vertex of the result has a disk or half-disk neighbourhood. Also
// settles which merges of duplicate vertices stay.
#include <algorithm>
#include <string>
#include <vector>

#include "core/cleaning/cleaning_steps.h"

namespace reebdex {
namespace {

// Gives every fan of faces its own vertex: the smallest input vertex among its corners that no
// other fan has taken (so that a merge of duplicates which only pinched two fans together is
// undone and the input numbering stays), or else a new copy of the vertex. Fans are found by
// rotating around the vertex across edges, which needs the consistent orientation.
class FanSplitter {
 public:
  FanSplitter(CleaningState& state, const EdgeTable& edges)
      : state_(state), edges_(edges), corner_count_(3 * static_cast<int>(state.triangles.size())) {}

  void run() {
    visited_.assign(corner_count_, 0);
    taken_.assign(state_.positions.size(), 0);
    split_.assign(state_.positions.size(), 0);
    for (int c = 0; c < corner_count_; ++c) {
      if (visited_[c]) continue;
      collect_fan(c);
      assign(vertex(c));
    }
  }

  // Input vertices some of whose corners now use another vertex.
  int merged_vertices() const {
    if (state_.sources.empty()) return 0;
    std::vector<char> merged(state_.positions.size(), 0);
    int count = 0;
    for (int c = 0; c < corner_count_; ++c) {
      int source = state_.sources[c / 3][c % 3];
      if (vertex(c) != source && !merged[source]) merged[source] = 1, ++count;
    }
    return count;
  }
  int split_vertices() const {
    return static_cast<int>(std::count(split_.begin(), split_.end(), 1));
  }
  int copies() const { return copies_; }

 private:
  int& vertex(int c) { return state_.triangles[c / 3][c % 3]; }
  int vertex(int c) const { return state_.triangles[c / 3][c % 3]; }

  // The corner at the same vertex in the face across the edge entering it (a half-edge and the
  // corner it starts from share their index), or -1 at a boundary.
  int next_around(int c) const {
    int o = edges_.opposite(3 * (c / 3) + (c % 3 + 2) % 3);
    return o >= 0 && vertex(o) == vertex(c) ? o : -1;
  }
  // The same across the edge leaving it.
  int previous_around(int c) const {
    int o = edges_.opposite(c);
    if (o < 0) return -1;
    int corner = 3 * (o / 3) + (o % 3 + 1) % 3;
    return vertex(corner) == vertex(c) ? corner : -1;
  }

  void collect_fan(int start) {
    fan_.clear();
    int c = start;
    do {
      fan_.push_back(c);
      visited_[c] = 1;
      c = next_around(c);
    } while (c >= 0 && !visited_[c]);
    if (c >= 0) return;  // closed around the vertex
    for (c = previous_around(start); c >= 0 && !visited_[c]; c = previous_around(c)) {
      fan_.push_back(c);
      visited_[c] = 1;
    }
  }

  void assign(int current) {
    int chosen = -1;
    for (int c : fan_) {
      int source = state_.sources.empty() ? current : state_.sources[c / 3][c % 3];
      if (!taken_[source] && (chosen < 0 || source < chosen)) chosen = source;
    }
    if (chosen < 0) {  // every input vertex here is used by another fan: a new copy
      Vec3 position = state_.positions[current];  // copied: push_back may reallocate
      state_.positions.push_back(position);
      taken_.push_back(0);
      split_.push_back(0);
      split_[current] = 1;
      chosen = static_cast<int>(state_.positions.size()) - 1;
      ++copies_;
    }
    taken_[chosen] = 1;
    for (int c : fan_) vertex(c) = chosen;
  }

  CleaningState& state_;
  const EdgeTable& edges_;
  int corner_count_;
  std::vector<char> visited_, taken_, split_;
  std::vector<int> fan_;
  int copies_ = 0;
};

}  // namespace

// The corners around a vertex fall into fans: faces joined through edges at the vertex.
void split_nonmanifold_vertices(CleaningState& state, const EdgeTable& edges) {
  FanSplitter splitter(state, edges);
  splitter.run();
  const int merged = splitter.merged_vertices(), split = splitter.split_vertices();
  state.sources.clear();  // not needed any more
  state.record("merged_duplicate_vertices", merged,
               "merged " + std::to_string(merged) + " vertices at the same position as another");
  state.record("split_nonmanifold_vertices", split,
               "split " + std::to_string(split) +
                   " vertices where separate fans of faces met, "
                   "adding " +
                   std::to_string(splitter.copies()) + " vertex copies");
}

}  // namespace reebdex
