#include "core/geodesics/fast_marching.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <utility>

namespace reebdex {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Unfolding steps allowed when looking for the vertex that splits an obtuse angle.
constexpr int kMaxUnfoldSteps = 24;

struct Vec2 {
  double x = 0, y = 0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.x + b.x, a.y + b.y};
}
inline Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.x - b.x, a.y - b.y};
}
inline Vec2 operator*(Vec2 a, double s) {
  return {a.x * s, a.y * s};
}
inline double dot2(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
inline double cross2(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
inline double norm2(Vec2 a) {
  return std::sqrt(dot2(a, a));
}

// The planar upwind update (Kimmel-Sethian): a plane wave through the support vertices S (value
// ts, at distance b from the target) and O (value to, distance a), with angle acos(c) at the
// target between them. Solves |grad T| = 1 for the target's value x = T - ts:
//   (a^2 + b^2 - 2abc) x^2 - 2 b u (b - ac) x + b^2 (u^2 - a^2 (1 - c^2)) = 0,   u = to - ts,
// keeps the larger root, and accepts it only if the characteristic reaching the target comes from
// inside the triangle (the wave's direction lies between the two sides): a x >= b c (x - u) and
// b (x - u) >= a c x, and x >= max(0, u). Otherwise +infinity (the caller keeps the Dijkstra edge
// updates). Used when the point-source update below has no solution.
inline double upwind_update(double ts, double to, double b, double a, double c) {
  const double u = to - ts;
  const double qa = a * a + b * b - 2 * a * b * c;
  const double qb = b * u * (b - a * c);
  const double qc = b * b * (u * u - a * a * (1 - c * c));
  const double disc = qb * qb - qa * qc;
  if (disc < 0 || qa <= 0) return kInf;
  const double x = (qb + std::sqrt(disc)) / qa;
  if (a * x < b * c * (x - u) || b * (x - u) < a * c * x || x < u || x < 0) return kInf;
  return ts + x;
}

// Point-source update: the virtual source S at distances ts from the self vertex (at (b, 0), the
// target at the origin) and to from the other (at a (c, sqrt(1 - c^2))), beyond the edge between
// them; T = |S| if S lies inside the target's angle (the straight ray from S crosses the edge
// between the supports). +infinity if the two circles do not meet or S is outside the angle.
// Exact whenever the supports' values are exact distances from one point of the unfolded plane,
// which the plane wave is not near a source; on the icosphere this is 6x more accurate.
inline double point_source_update(double ts, double to, double b, double a, double c) {
  // Self at A = (b, 0), other at B = (bx, by); e = B - A, n = (ey, -ex) its normal pointing away
  // from the target. With X = x l and Y = y l (x, y: coordinates of S along e and n from A):
  const double bx = a * c, by = a * std::sqrt(std::max(0.0, 1 - c * c));
  const double ex = bx - b, ey = by;
  const double l2 = ex * ex + ey * ey;
  const double X = 0.5 * (ts * ts - to * to + l2);
  const double Y2 = ts * ts * l2 - X * X;
  if (!(Y2 >= 0) || !(l2 > 0)) return kInf;
  const double Y = std::sqrt(Y2);
  const double inv = 1 / l2;
  const double sx = b + (ex * X + ey * Y) * inv;
  const double sy = (ey * X - ex * Y) * inv;
  // Inside the angle: cross(A, S) >= 0 and cross(S, B) >= 0.
  if (sy < 0 || sx * by - sy * bx < 0) return kInf;
  return std::sqrt(sx * sx + sy * sy);
}

struct HeapEntry {
  double key;
  int vertex;
};

// Binary min-heap on key with lazy deletion (stale entries are skipped when popped).
class MinHeap {
 public:
  explicit MinHeap(std::vector<HeapEntry>& storage) : h_(storage) { h_.clear(); }
  bool empty() const { return h_.empty(); }
  void push(double key, int vertex) {
    std::size_t i = h_.size();
    h_.push_back({key, vertex});
    while (i > 0) {
      const std::size_t parent = (i - 1) / 2;
      if (h_[parent].key <= key) break;
      h_[i] = h_[parent];
      i = parent;
    }
    h_[i] = {key, vertex};
  }
  HeapEntry pop() {
    HeapEntry* h = h_.data();
    const HeapEntry top = h[0];
    const HeapEntry last = h_.back();
    h_.pop_back();
    const std::size_t n = h_.size();
    if (n > 0) {
      std::size_t i = 0;
      for (;;) {
        std::size_t child = 2 * i + 1;
        if (child + 1 < n) {
          child += h[child + 1].key < h[child].key;  // branch-free choice of the smaller child
        } else if (child >= n) {
          break;
        }
        if (h[child].key >= last.key) break;
        h[i] = h[child];
        i = child;
      }
      h[i] = last;
    }
    return top;
  }
  const HeapEntry& top() const { return h_[0]; }

 private:
  std::vector<HeapEntry>& h_;
};

// Scratch space sized for meshes up to this many vertices is kept by a thread between solvers;
// larger (about 40 bytes a vertex with the heap) is given back when its solver goes.
constexpr std::size_t kKeptScratchVertices = 200'000;

struct Scratch {
  std::vector<HeapEntry> heap;
  std::vector<std::uint8_t> accepted;
  std::vector<double> value;
  std::vector<int> front;
  void release_if_over(std::size_t vertices) {
    if (accepted.size() > vertices) *this = Scratch{};
  }
};

Scratch& thread_scratch() {
  thread_local Scratch scratch;
  return scratch;
}

}  // namespace

FastMarchingSolver::FastMarchingSolver(const TriangleMesh& mesh, const AnalysisDeadline& deadline)
    : vertex_count_(mesh.vertex_count()) {
  const std::vector<Vec3>& p = mesh.positions;
  // Valid triangles only (a clean mesh's are all valid: no copy then).
  std::vector<Triangle> valid;
  const std::vector<Triangle>* triangles = &mesh.triangles;
  auto is_valid = [&](const Triangle& t) {
    bool ok = t[0] != t[1] && t[1] != t[2] && t[2] != t[0];
    for (int v : t) ok = ok && v >= 0 && v < vertex_count_;
    return ok;
  };
  if (!std::all_of(mesh.triangles.begin(), mesh.triangles.end(), is_valid)) {
    std::copy_if(mesh.triangles.begin(), mesh.triangles.end(), std::back_inserter(valid), is_valid);
    triangles = &valid;
  }
  const std::vector<Triangle>& tris = *triangles;
  const int nt = static_cast<int>(tris.size());
  DeadlineTicker ticker(deadline);
  // Cut short: an empty solver, which the caller, checking its deadline, never uses.
  auto give_up = [&] { *this = FastMarchingSolver(TriangleMesh{}); };

  // Triangle across each edge (t[k], t[k+1]); -1 on the boundary or at a non-manifold edge.
  // Half-edges are bucketed by their smaller vertex and matched within their bucket: linear, and
  // a quarter of the memory of sorting (edge key, half-edge) pairs.
  std::vector<std::array<int, 3>> across(nt, {-1, -1, -1});
  {
    auto low = [&](int h) { return std::min(tris[h / 3][h % 3], tris[h / 3][(h + 1) % 3]); };
    auto high = [&](int h) { return std::max(tris[h / 3][h % 3], tris[h / 3][(h + 1) % 3]); };
    std::vector<int> start(static_cast<std::size_t>(vertex_count_) + 1, 0);
    for (int h = 0; h < 3 * nt; ++h) ++start[low(h) + 1];
    for (int v = 0; v < vertex_count_; ++v) start[v + 1] += start[v];
    std::vector<int> bucketed(3 * static_cast<std::size_t>(nt));
    {
      std::vector<int> fill(start.begin(), start.end() - 1);
      for (int h = 0; h < 3 * nt; ++h) bucketed[fill[low(h)]++] = h;
    }
    for (int v = 0; v < vertex_count_; ++v) {
      if (ticker.tick()) {
        give_up();
        return;
      }
      int* first = bucketed.data() + start[v];
      int* last = bucketed.data() + start[v + 1];
      std::sort(first, last, [&](int a, int b) { return high(a) < high(b); });
      for (int* i = first; i < last;) {
        int* j = i;
        while (j < last && high(*j) == high(*i)) ++j;
        if (j - i == 2) {
          const int h0 = i[0], h1 = i[1];
          across[h0 / 3][h0 % 3] = h1 / 3;
          across[h1 / 3][h1 % 3] = h0 / 3;
        }
        i = j;
      }
    }
  }

  // Internal vertex order: along a Morton (Z-order) curve of the positions, so that a sweep's
  // memory accesses stay local whatever the input numbering (and results do not depend on it).
  internal_of_.resize(vertex_count_);
  original_of_.resize(vertex_count_);
  {
    Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
    for (const Vec3& q : p) {
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
    }
    const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-300});
    auto spread = [](std::uint64_t x) {  // 21 bits -> every third bit
      x &= 0x1fffff;
      x = (x | x << 32) & 0x1f00000000ffffULL;
      x = (x | x << 16) & 0x1f0000ff0000ffULL;
      x = (x | x << 8) & 0x100f00f00f00f00fULL;
      x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
      x = (x | x << 2) & 0x1249249249249249ULL;
      return x;
    };
    auto quantise = [&](double v, double l) {
      const double t = (v - l) / extent;
      return static_cast<std::uint64_t>(std::clamp(t, 0.0, 1.0) * 2097151.0);
    };
    std::vector<std::pair<std::uint64_t, int>> keys(vertex_count_);
    for (int v = 0; v < vertex_count_; ++v) {
      const Vec3& q = p[v];
      const bool finite = std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
      const std::uint64_t key = finite ? spread(quantise(q.x, lo.x)) |
                                             spread(quantise(q.y, lo.y)) << 1 |
                                             spread(quantise(q.z, lo.z)) << 2
                                       : ~std::uint64_t{0};
      keys[v] = {key, v};
    }
    std::sort(keys.begin(), keys.end());
    for (int i = 0; i < vertex_count_; ++i) {
      original_of_[i] = keys[i].second;
      internal_of_[keys[i].second] = i;
    }
  }
  if (ticker.tick()) {
    give_up();
    return;
  }

  // Obtuse corners first: unfold the triangles beyond the opposite edge along the angle's
  // bisector until a vertex d lies in the section of directions making acute angles with both
  // sides; then (c, a, d) and (c, d, b) are acute virtual triangles and c-d a virtual edge.
  // One entry per obtuse corner, in corner order (d = -1: none found, edge updates only).
  struct Split {
    int d;
    float ld, cos_ad, cos_db;
  };
  std::vector<Split> splits;
  for (int t = 0; t < nt; ++t) {
    if (ticker.tick()) {
      give_up();
      return;
    }
    for (int k = 0; k < 3; ++k) {
      const int c = tris[t][k], a = tris[t][(k + 1) % 3], b = tris[t][(k + 2) % 3];
      const Vec3 ca = p[a] - p[c], cb = p[b] - p[c];
      const double la = norm(ca), lb = norm(cb);
      const double area2 = norm(cross(ca, cb));  // twice the area
      if (!(la > 0) || !(lb > 0) || !(area2 > 1e-12 * la * lb)) {
        ++stats_.degenerate_corners;
        continue;
      }
      const double cosc = std::clamp(dot(ca, cb) / (la * lb), -1.0, 1.0);
      if (cosc >= 0) continue;
      ++stats_.obtuse_corners;
      const Vec2 a2{la, 0.0};
      const Vec2 b2{lb * cosc, lb * std::sqrt(std::max(0.0, 1 - cosc * cosc))};
      const Vec2 bisector = a2 * (1 / la) + b2 * (1 / lb);
      int pi = a, qi = b, cur = t, edge_k = (k + 1) % 3;  // edge (pi, qi) is tris[cur][edge_k..]
      Vec2 p2 = a2, q2 = b2;
      Split split{-1, 0, 0, 0};
      for (int step = 0; step < kMaxUnfoldSteps; ++step) {
        const int next = across[cur][edge_k];
        if (next < 0) break;
        // Third vertex of `next` and its position unfolded across (pi, qi), away from c.
        int m = 0;
        while (m < 3 && (tris[next][m] == pi || tris[next][m] == qi)) ++m;
        if (m == 3) break;
        const int d = tris[next][m];
        if (d == c || d == a || d == b) break;
        const Vec2 e = q2 - p2;
        const double le = norm2(e);
        if (!(le > 0)) break;
        const double rp = norm(p[d] - p[pi]), rq = norm(p[d] - p[qi]);
        const double x = (rp * rp - rq * rq + le * le) / (2 * le);
        const double y = std::sqrt(std::max(0.0, rp * rp - x * x));
        Vec2 n{-e.y / le, e.x / le};
        if (dot2(n, p2) < 0) n = n * -1.0;  // c (the origin) is on the other side
        const Vec2 d2 = p2 + e * (x / le) + n * y;
        const double ld = norm2(d2);
        const double cad = dot2(d2, a2) / (ld * la), cdb = dot2(d2, b2) / (ld * lb);
        if (cad > 1e-9 && cdb > 1e-9) {
          split = {d, static_cast<float>(ld), static_cast<float>(std::min(cad, 1.0)),
                   static_cast<float>(std::min(cdb, 1.0))};
          ++stats_.virtual_edges;
          break;
        }
        // Continue through the edge of `next` that the bisector crosses.
        int np, nq;
        Vec2 np2, nq2;
        if (cross2(bisector, d2) < 0) {  // d on a's side of the bisector: cross (d, qi)
          np = d, nq = qi, np2 = d2, nq2 = q2;
        } else {
          np = pi, nq = d, np2 = p2, nq2 = d2;
        }
        int nk = -1;
        for (int j = 0; j < 3; ++j) {
          const int u = tris[next][j], v = tris[next][(j + 1) % 3];
          if ((u == np && v == nq) || (u == nq && v == np)) nk = j;
        }
        if (nk < 0) break;
        pi = np, qi = nq, p2 = np2, q2 = nq2, cur = next, edge_k = nk;
      }
      splits.push_back(split);
    }
  }
  across = {};

  // The triangle updates of every corner, in corner order, handed to emit(support, update):
  // once to count them per support vertex, once to write them into their buckets (so that no
  // list of all of them, as large again as updates_, is ever held).
  auto for_each_update = [&](auto&& emit) {
    std::size_t next_split = 0;
    auto triangle = [&](int target, int s, int o, float ls, float lo, float cosine) {
      emit(s, Update{target, o, ls, lo, cosine});
      emit(o, Update{target, s, lo, ls, cosine});
    };
    auto edge = [&](int target, int s, double ls) {
      emit(s, Update{target, -1, static_cast<float>(ls), 0.0f, 0.0f});
    };
    for (int t = 0; t < nt; ++t) {
      if (ticker.tick()) return false;
      for (int k = 0; k < 3; ++k) {
        const int c = tris[t][k], a = tris[t][(k + 1) % 3], b = tris[t][(k + 2) % 3];
        const Vec3 ca = p[a] - p[c], cb = p[b] - p[c];
        const double la = norm(ca), lb = norm(cb);
        const double area2 = norm(cross(ca, cb));
        if (!(la > 0) || !(lb > 0) || !(area2 > 1e-12 * la * lb)) {
          edge(c, a, la);
          edge(c, b, lb);
          continue;
        }
        const double cosc = std::clamp(dot(ca, cb) / (la * lb), -1.0, 1.0);
        const float fa = static_cast<float>(la), fb = static_cast<float>(lb);
        if (cosc >= 0) {
          triangle(c, a, b, fa, fb, static_cast<float>(cosc));
          continue;
        }
        const Split& split = splits[next_split++];
        if (split.d >= 0) {
          triangle(c, a, split.d, fa, split.ld, split.cos_ad);
          triangle(c, split.d, b, split.ld, fb, split.cos_db);
        } else {
          edge(c, a, la);
          edge(c, b, lb);
        }
      }
    }
    return true;
  };

  offsets_.assign(static_cast<std::size_t>(vertex_count_) + 1, 0);
  if (!for_each_update(
          [&](int support, const Update&) { ++offsets_[internal_of_[support] + 1]; })) {
    give_up();
    return;
  }
  for (int v = 0; v < vertex_count_; ++v) offsets_[v + 1] += offsets_[v];
  updates_.reset(new Update[offsets_.back()]);  // uninitialised: every entry is written below
  std::vector<int> fill(offsets_.begin(), offsets_.end() - 1);
  const bool written = for_each_update([&](int support, Update u) {
    u.target = internal_of_[u.target];
    if (u.other >= 0) u.other = internal_of_[u.other];
    updates_[fill[internal_of_[support]]++] = u;
  });
  if (!written) {
    give_up();
    return;
  }
}

std::vector<double> FastMarchingSolver::distances(std::span<const int> sources, double max_distance,
                                                  const AnalysisDeadline& deadline) const {
  std::vector<double> out;
  distances(sources, out, max_distance, deadline);
  return out;
}

FastMarchingSolver::~FastMarchingSolver() {
  thread_scratch().release_if_over(kKeptScratchVertices);
}

namespace {

// The marching loop over internal indices. With several sources, each vertex also remembers
// which source's front gave its value (`front`), and a triangle update only combines two
// supports of the same front: a virtual source fitted to values from two different sources
// means nothing (near the bisector of two sources on the icosphere it underestimated by up to
// 1.7 %). Edge updates are always taken.
template <bool kMulti, class UpdateT>
void march(const UpdateT* updates, const int* offsets, double* T, std::uint8_t* accepted,
           int* front, MinHeap& heap, double max_distance, const AnalysisDeadline& deadline) {
  DeadlineTicker ticker(deadline);
  while (!heap.empty()) {
    if (ticker.tick()) break;
    const HeapEntry top = heap.pop();
    const int v = top.vertex;
    if (accepted[v] || top.key > T[v]) continue;  // stale entry
    if (top.key > max_distance) break;
    accepted[v] = 1;
    // The next vertex is most likely the new top: fetch its updates while this one is processed.
    if (!heap.empty()) {
      const int next = heap.top().vertex;
      const char* line = reinterpret_cast<const char*>(updates + offsets[next]);
      const char* last = reinterpret_cast<const char*>(updates + offsets[next + 1]);
      for (; line < last; line += 64) __builtin_prefetch(line);
    }
    const double tv = T[v];
    const int fv = kMulti ? front[v] : 0;
    // A source's first updates set its one-ring to the exact edge lengths.
    for (int i = offsets[v], end = offsets[v + 1]; i < end; ++i) {
      const UpdateT& u = updates[i];
      const int target = u.target;
      if (accepted[target]) continue;
      double t = tv + u.len_self;
      if (u.other >= 0 && accepted[u.other] && (!kMulti || front[u.other] == fv)) {
        double x = point_source_update(tv, T[u.other], u.len_self, u.len_other, u.cos_angle);
        if (x == kInf) x = upwind_update(tv, T[u.other], u.len_self, u.len_other, u.cos_angle);
        t = std::min(t, x);
      }
      if (t < T[target]) {
        T[target] = t;
        if (kMulti) front[target] = fv;
        heap.push(t, target);
      }
    }
  }
}

}  // namespace

void FastMarchingSolver::distances(std::span<const int> sources, std::vector<double>& out,
                                   double max_distance, const AnalysisDeadline& deadline) const {
  const int n = vertex_count_;
  out.assign(static_cast<std::size_t>(n), kInf);
  if (n == 0) return;
  Scratch& scratch = thread_scratch();
  if (scratch.accepted.size() < static_cast<std::size_t>(n)) {
    scratch.accepted.resize(n);
    scratch.value.resize(n);
    scratch.front.resize(n);
  }
  std::uint8_t* accepted = scratch.accepted.data();
  double* T = scratch.value.data();  // internal order
  int* front = scratch.front.data();
  std::fill(accepted, accepted + n, std::uint8_t{0});
  std::fill(T, T + n, kInf);
  MinHeap heap(scratch.heap);

  int distinct = 0;
  for (int source : sources) {
    if (source < 0 || source >= n) continue;
    const int s = internal_of_[source];
    if (T[s] == 0) continue;
    T[s] = 0;
    front[s] = s;
    heap.push(0, s);
    ++distinct;
  }
  if (distinct > 1)
    march<true>(updates_.get(), offsets_.data(), T, accepted, front, heap, max_distance, deadline);
  else
    march<false>(updates_.get(), offsets_.data(), T, accepted, front, heap, max_distance, deadline);

  // Only accepted vertices have final values; with an early stop the rest stay +infinity.
  const int* original = original_of_.data();
  double* o = out.data();
  for (int i = 0; i < n; ++i)
    if (accepted[i]) o[original[i]] = T[i];
}

std::vector<double> geodesic_distances(const TriangleMesh& mesh, std::span<const int> sources) {
  return FastMarchingSolver(mesh).distances(sources);
}

}  // namespace reebdex
