// Cleaning steps on the triangle list: refuse edges with more than two faces, keep the largest
// edge-connected component and orient it consistently.
#include <string>
#include <utility>
#include <vector>

#include "core/cleaning/cleaning_steps.h"

namespace reebdex {
namespace {

struct Component {
  int first_face = 0;
  int face_count = 0;
  int conflict = -1;  // a half-edge along which the orientations cannot agree, or -1
};

// Labels faces by edge-connected component and, walking each one breadth-first, decides which
// faces to flip so that the two faces of every edge run along it in opposite directions.
class ComponentWalker {
 public:
  ComponentWalker(const std::vector<Triangle>& triangles, const EdgeTable& edges)
      : triangles_(triangles),
        edges_(edges),
        label_(triangles.size(), -1),
        flip_(triangles.size(), 0) {}

  void run() {
    for (int t = 0; t < static_cast<int>(triangles_.size()); ++t)
      if (label_[t] < 0) walk(t);
  }

  const std::vector<Component>& components() const { return components_; }
  int label(int t) const { return label_[t]; }
  bool flip(int t) const { return flip_[t]; }

 private:
  void walk(int seed) {
    const int id = static_cast<int>(components_.size());
    components_.push_back(Component{seed, 0, -1});
    queue_.assign(1, seed);
    label_[seed] = id;
    for (std::size_t next = 0; next < queue_.size(); ++next) {
      int t = queue_[next];
      ++components_[id].face_count;
      for (int h = 3 * t; h < 3 * t + 3; ++h) visit_across(h, id);
    }
  }

  void visit_across(int h, int id) {
    int other = edges_.opposite(h);
    if (other < 0) return;
    int t = h / 3, u = other / 3;
    // Same raw direction along the edge means exactly one of the two must be flipped.
    bool same_direction = half_edge_from(triangles_, h) == half_edge_from(triangles_, other);
    char wanted = static_cast<char>(same_direction != static_cast<bool>(flip_[t]));
    if (label_[u] < 0) {
      label_[u] = id;
      flip_[u] = wanted;
      queue_.push_back(u);
    } else if (flip_[u] != wanted && components_[id].conflict < 0) {
      components_[id].conflict = h;
    }
  }

  const std::vector<Triangle>& triangles_;
  const EdgeTable& edges_;
  std::vector<int> label_;
  std::vector<char> flip_;
  std::vector<int> queue_;
  std::vector<Component> components_;
};

int largest_component(const std::vector<Component>& components) {
  int best = 0;
  for (int c = 1; c < static_cast<int>(components.size()); ++c)
    if (components[c].face_count > components[best].face_count) best = c;
  return best;
}

// Flips the faces of component `kept` that disagree with the orientation most of its faces already
// have; returns how many.
int apply_flips(CleaningState& state, const ComponentWalker& walker, int kept) {
  const int face_count = static_cast<int>(state.triangles.size());
  int flips = 0;
  for (int t = 0; t < face_count; ++t) flips += walker.label(t) == kept && walker.flip(t) ? 1 : 0;
  const bool invert = 2 * flips > walker.components()[kept].face_count;
  for (int t = 0; t < face_count; ++t) {
    if (walker.label(t) != kept || walker.flip(t) == invert) continue;
    std::swap(state.triangles[t][1], state.triangles[t][2]);
    if (!state.sources.empty()) std::swap(state.sources[t][1], state.sources[t][2]);
  }
  return invert ? walker.components()[kept].face_count - flips : flips;
}

// The share of the surface's area outside component `kept`.
double dropped_area_fraction(const CleaningState& state, const ComponentWalker& walker, int kept) {
  double total = 0, dropped = 0;
  for (std::size_t t = 0; t < state.triangles.size(); ++t) {
    const Triangle& f = state.triangles[t];
    const double a =
        triangle_area(state.positions[f[0]], state.positions[f[1]], state.positions[f[2]]);
    total += a;
    if (walker.label(static_cast<int>(t)) != kept) dropped += a;
  }
  return total > 0 ? dropped / total : 0;
}

std::string edge_name(int a, int b) {
  std::string name = "(";
  name += std::to_string(a);
  name += ", ";
  name += std::to_string(b);
  name += ")";
  return name;
}

}  // namespace

std::optional<Error> check_manifold_edges(const CleaningState&, const EdgeTable& edges) {
  const EdgeTable::Overshared& edge = edges.overshared();
  if (edge.edges == 0) return std::nullopt;
  return make_error("mesh_not_manifold", "the edge between vertices " + std::to_string(edge.a) +
                                             " and " + std::to_string(edge.b) + " is shared by " +
                                             std::to_string(edge.face_count) + " faces (" +
                                             std::to_string(edge.edges) + " such edges in all)");
}

std::optional<Error> keep_largest_component_oriented(CleaningState& state, const EdgeTable& edges,
                                                     bool& changed) {
  ComponentWalker walker(state.triangles, edges);
  walker.run();
  const std::vector<Component>& components = walker.components();
  const int kept = largest_component(components);
  if (int h = components[kept].conflict; h >= 0)
    return make_error(
        "mesh_not_orientable",
        "the surface is not orientable (like a Moebius strip): its faces cannot "
        "be oriented consistently around edge " +
            edge_name(half_edge_from(state.triangles, h), half_edge_to(state.triangles, h)));
  const int face_count = static_cast<int>(state.triangles.size());
  const int reoriented = apply_flips(state, walker, kept);
  if (components.size() > 1)
    state.dropped_area_fraction = dropped_area_fraction(state, walker, kept);
  state.keep_triangles([&](std::size_t t) { return walker.label(static_cast<int>(t)) == kept; });
  const int dropped = static_cast<int>(components.size()) - 1;
  changed = dropped > 0 || reoriented > 0;
  state.record("dropped_components", dropped,
               "kept the largest of " + std::to_string(components.size()) +
                   " connected components (" + std::to_string(components[kept].face_count) +
                   " faces) and dropped " + std::to_string(dropped) + " with " +
                   std::to_string(face_count - components[kept].face_count) + " faces");
  state.record(
      "reoriented_faces", reoriented,
      "flipped " + std::to_string(reoriented) + " faces to orient the surface consistently");
  return std::nullopt;
}

}  // namespace reebdex
