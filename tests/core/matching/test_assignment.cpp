// Minimum-cost assignment against brute-force enumeration (small sizes) and an independent
// min-cost-flow solver (30 x 30), plus edge cases, determinism and allocation-free reuse.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/matching/assignment.h"

// Counts heap allocations, so that a test can check that reusing a solver allocates nothing.
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Out of line, so that the compiler does not see free() meet operator new at inlined call sites
// (-Wmismatched-new-delete): the replacement pair is consistent.
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace reebdex {
namespace {

using Pairs = std::vector<std::pair<int, int>>;

// Minimum over all injections of the shorter side into the longer one, by exhaustive search.
double brute_force(const std::vector<double>& c, int rows, int cols) {
  if (rows == 0 || cols == 0) return 0;
  const bool by_rows = rows <= cols;  // enumerate the shorter side
  const int n = by_rows ? rows : cols;
  const int m = by_rows ? cols : rows;
  std::vector<bool> used(m, false);
  double best = std::numeric_limits<double>::infinity();
  auto at = [&](int a, int b) { return by_rows ? c[a * cols + b] : c[b * cols + a]; };
  auto rec = [&](auto&& self, int a, double sum) -> void {
    if (a == n) {
      best = std::min(best, sum);
      return;
    }
    for (int b = 0; b < m; ++b) {
      if (used[b]) continue;
      used[b] = true;
      self(self, a + 1, sum + at(a, b));
      used[b] = false;
    }
  };
  rec(rec, 0, 0.0);
  return best;
}

// Independent reference for sizes beyond brute force: successive shortest paths by Bellman-Ford
// on the residual graph of source -> rows -> columns -> sink (unit capacities). No potentials, so
// it shares nothing with the solver under test but the problem. Returns the optimal cost.
double min_cost_flow(const std::vector<double>& c, int rows, int cols, Pairs* pairs = nullptr) {
  struct Edge {
    int to, rev, cap;
    double cost;
  };
  const int source = 0, sink = rows + cols + 1, nodes = rows + cols + 2;
  std::vector<std::vector<Edge>> g(nodes);
  auto add = [&](int a, int b, double w) {
    g[a].push_back({b, static_cast<int>(g[b].size()), 1, w});
    g[b].push_back({a, static_cast<int>(g[a].size()) - 1, 0, -w});
  };
  for (int r = 0; r < rows; ++r) add(source, 1 + r, 0);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) add(1 + r, 1 + rows + k, c[r * cols + k]);
  for (int k = 0; k < cols; ++k) add(1 + rows + k, sink, 0);

  const double inf = std::numeric_limits<double>::infinity();
  double total = 0;
  for (int flow = 0; flow < std::min(rows, cols); ++flow) {
    std::vector<double> d(nodes, inf);
    std::vector<std::pair<int, int>> via(nodes, {-1, -1});  // (node, edge index)
    d[source] = 0;
    for (bool changed = true; changed;) {
      changed = false;
      for (int a = 0; a < nodes; ++a) {
        if (d[a] == inf) continue;
        for (int e = 0; e < static_cast<int>(g[a].size()); ++e) {
          const Edge& ed = g[a][e];
          if (ed.cap > 0 && d[a] + ed.cost < d[ed.to] - 1e-12) {
            d[ed.to] = d[a] + ed.cost;
            via[ed.to] = {a, e};
            changed = true;
          }
        }
      }
    }
    for (int x = sink; x != source;) {
      auto [a, e] = via[x];
      Edge& ed = g[a][e];
      ed.cap -= 1;
      g[x][ed.rev].cap += 1;
      total += ed.cost;
      x = a;
    }
  }
  if (pairs) {
    pairs->clear();
    for (int r = 0; r < rows; ++r)
      for (const Edge& ed : g[1 + r])
        if (ed.to > rows && ed.to <= rows + cols && ed.cap == 0)
          pairs->emplace_back(r, ed.to - 1 - rows);
  }
  return total;
}

// The pairs are min(rows, cols) in-range (row, column) pairs, sorted by row, no row or column
// twice, and their entries add up to the reported cost.
template <class T>
void expect_valid(const std::vector<T>& c, int rows, int cols, const Pairs& pairs, double cost) {
  ASSERT_EQ(pairs.size(), static_cast<std::size_t>(std::min(rows, cols)));
  std::vector<bool> col_used(cols, false);
  double sum = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [r, col] = pairs[k];
    ASSERT_GE(r, 0);
    ASSERT_LT(r, rows);
    ASSERT_GE(col, 0);
    ASSERT_LT(col, cols);
    if (k > 0) {
      ASSERT_LT(pairs[k - 1].first, r) << "rows sorted, each once";
    }
    ASSERT_FALSE(col_used[col]) << "column " << col << " used twice";
    col_used[col] = true;
    sum += static_cast<double>(c[r * cols + col]);
  }
  EXPECT_NEAR(sum, cost, 1e-9);
}

enum class Costs { kSmallInts, kInts, kReals, kSignedInts, kSignedReals };

std::vector<double> random_matrix(std::mt19937& rng, int rows, int cols, Costs kind) {
  std::vector<double> c(rows * cols);
  std::uniform_int_distribution<int> small(0, 3), ints(0, 20), signed_ints(-5, 5);
  std::uniform_real_distribution<double> reals(0.0, 1.0), signed_reals(-1.0, 1.0);
  for (double& x : c) {
    switch (kind) {
      case Costs::kSmallInts:
        x = small(rng);
        break;
      case Costs::kInts:
        x = ints(rng);
        break;
      case Costs::kReals:
        x = reals(rng);
        break;
      case Costs::kSignedInts:
        x = signed_ints(rng);
        break;
      case Costs::kSignedReals:
        x = signed_reals(rng);
        break;
    }
  }
  return c;
}

// Every shape from 1x1 to 8x8 (square, rows < cols and rows > cols), 4 matrices of each of the five
// cost kinds (integers 0..3 and 0..20 with many ties, reals in [0, 1), and signed integers and
// reals) = 1280 matrices, fixed seed; the optimal cost equals brute force within 1e-9 and the pairs
// are a valid injection summing to it. One AssignmentSolver is reused for all, in a scrambled
// size order, so stale scratch from a previous size would show.
TEST(Assignment, MatchesBruteForceOnAllSmallShapes) {
  std::mt19937 rng(20240611);
  struct Case {
    int rows, cols;
    Costs kind;
  };
  std::vector<Case> cases;
  for (int rows = 1; rows <= 8; ++rows)
    for (int cols = 1; cols <= 8; ++cols)
      for (Costs kind : {Costs::kSmallInts, Costs::kInts, Costs::kReals, Costs::kSignedInts,
                         Costs::kSignedReals})
        for (int rep = 0; rep < 4; ++rep) cases.push_back({rows, cols, kind});
  std::shuffle(cases.begin(), cases.end(), rng);
  ASSERT_GE(cases.size(), 1000u);

  AssignmentSolver solver;
  Pairs pairs;
  for (const Case& cs : cases) {
    const auto c = random_matrix(rng, cs.rows, cs.cols, cs.kind);
    const double cost = solver.solve(c, cs.rows, cs.cols, &pairs);
    ASSERT_NEAR(cost, brute_force(c, cs.rows, cs.cols), 1e-9)
        << cs.rows << " x " << cs.cols << " kind " << static_cast<int>(cs.kind);
    expect_valid(c, cs.rows, cs.cols, pairs, cost);
  }
}

// The one-off function agrees with the reused solver (same cost, same pairs) on random shapes.
TEST(Assignment, FreeFunctionAgreesWithSolver) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> size(1, 8);
  AssignmentSolver solver;
  Pairs pairs;
  for (int t = 0; t < 200; ++t) {
    const int rows = size(rng), cols = size(rng);
    const auto c = random_matrix(rng, rows, cols, Costs::kSmallInts);
    const Assignment a = min_cost_assignment(c, rows, cols);
    const double cost = solver.solve(c, rows, cols, &pairs);
    EXPECT_EQ(a.cost, cost);
    EXPECT_EQ(a.pairs, pairs);
  }
}

// Float matrices (as callers compute chart distances): the cost equals brute force on the same
// values read as doubles, the pairs are valid, and the float and double overloads agree exactly.
TEST(Assignment, FloatMatricesMatchBruteForce) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> size(1, 8);
  std::uniform_real_distribution<float> reals(0.0f, 3.0f);
  AssignmentSolver solver;
  Pairs pairs, pairs_double;
  for (int t = 0; t < 300; ++t) {
    const int rows = size(rng), cols = size(rng);
    std::vector<float> f(rows * cols);
    for (float& x : f) x = t % 2 ? reals(rng) : static_cast<float>(static_cast<int>(reals(rng)));
    const std::vector<double> d(f.begin(), f.end());
    const double cost = solver.solve(std::span<const float>(f), rows, cols, &pairs);
    ASSERT_NEAR(cost, brute_force(d, rows, cols), 1e-9) << rows << " x " << cols;
    expect_valid(f, rows, cols, pairs, cost);
    EXPECT_EQ(cost, solver.solve(d, rows, cols, &pairs_double));
    EXPECT_EQ(pairs, pairs_double);
    const Assignment a = min_cost_assignment(std::span<const float>(f), rows, cols);
    EXPECT_EQ(a.cost, cost);
    EXPECT_EQ(a.pairs, pairs);
  }
}

// The reference min-cost-flow solver itself agrees with brute force (so that the 30 x 30 test
// below compares against something known to be right).
TEST(Assignment, ReferenceFlowSolverMatchesBruteForce) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> size(1, 6);
  for (int t = 0; t < 200; ++t) {
    const int rows = size(rng), cols = size(rng);
    const auto c = random_matrix(rng, rows, cols, t % 2 ? Costs::kSignedReals : Costs::kSmallInts);
    Pairs pairs;
    const double cost = min_cost_flow(c, rows, cols, &pairs);
    ASSERT_NEAR(cost, brute_force(c, rows, cols), 1e-9);
    expect_valid(c, rows, cols, pairs, cost);
  }
}

// Sizes up to 30 (30 x 30, 30 x 17, 17 x 30, 30 x 1, 29 x 30 ...) against min-cost flow, with each
// cost kind and float input too: same optimal cost within 1e-9, valid pairs.
TEST(Assignment, MatchesMinCostFlowUpTo30) {
  std::mt19937 rng(30);
  const std::vector<std::pair<int, int>> shapes = {{30, 30}, {30, 30}, {30, 17}, {17, 30},
                                                   {30, 1},  {1, 30},  {29, 30}, {30, 29},
                                                   {12, 12}, {13, 13}, {25, 30}};
  AssignmentSolver solver;
  Pairs pairs;
  for (auto [rows, cols] : shapes) {
    for (Costs kind : {Costs::kSmallInts, Costs::kInts, Costs::kReals, Costs::kSignedInts,
                       Costs::kSignedReals}) {
      const auto c = random_matrix(rng, rows, cols, kind);
      const double expected = min_cost_flow(c, rows, cols);
      const double cost = solver.solve(c, rows, cols, &pairs);
      ASSERT_NEAR(cost, expected, 1e-9)
          << rows << " x " << cols << " kind " << static_cast<int>(kind);
      expect_valid(c, rows, cols, pairs, cost);

      const std::vector<float> f(c.begin(), c.end());
      const std::vector<double> fd(f.begin(), f.end());
      const double cost_f = solver.solve(std::span<const float>(f), rows, cols, &pairs);
      ASSERT_NEAR(cost_f, min_cost_flow(fd, rows, cols), 1e-9);
      expect_valid(f, rows, cols, pairs, cost_f);
    }
  }
}

// Empty matrices (0 x 0, 0 x N, N x 0): cost 0 and no pairs; a pairs vector passed in is cleared.
TEST(Assignment, EmptyMatrices) {
  AssignmentSolver solver;
  Pairs pairs = {{1, 2}};
  const std::vector<double> none;
  for (auto [rows, cols] : std::vector<std::pair<int, int>>{{0, 0}, {0, 5}, {5, 0}}) {
    pairs = {{1, 2}};
    EXPECT_EQ(solver.solve(none, rows, cols, &pairs), 0.0);
    EXPECT_TRUE(pairs.empty());
    const Assignment a = min_cost_assignment(none, rows, cols);
    EXPECT_EQ(a.cost, 0.0);
    EXPECT_TRUE(a.pairs.empty());
  }
  EXPECT_EQ(solver.solve(std::span<const float>(), 0, 3, &pairs), 0.0);
  EXPECT_TRUE(pairs.empty());
}

// 1 x N picks the row's smallest entry, N x 1 the column's smallest (the first of equal minima),
// including negative values.
TEST(Assignment, SingleRowAndSingleColumn) {
  const std::vector<double> v = {4, -2, 7, -2, 0};
  const Assignment row = min_cost_assignment(v, 1, 5);
  EXPECT_EQ(row.cost, -2);
  EXPECT_EQ(row.pairs, (Pairs{{0, 1}}));
  const Assignment col = min_cost_assignment(v, 5, 1);
  EXPECT_EQ(col.cost, -2);
  EXPECT_EQ(col.pairs, (Pairs{{1, 0}}));
  const Assignment one = min_cost_assignment(std::vector<double>{3.5}, 1, 1);
  EXPECT_EQ(one.cost, 3.5);
  EXPECT_EQ(one.pairs, (Pairs{{0, 0}}));
}

// Worked by hand: of the six permutations of
//   4 1 3
//   2 0 5
//   3 2 2
// the diagonal costs 6, (0,0)(1,2)(2,1) 11, (0,1)(1,0)(2,2) 5, (0,1)(1,2)(2,0) 9,
// (0,2)(1,0)(2,1) 7, (0,2)(1,1)(2,0) 6: the unique optimum is 5, with pairs (0,1) (1,0) (2,2).
// The transposed matrix has the transposed optimum.
TEST(Assignment, HandWorked3x3) {
  const std::vector<double> c = {4, 1, 3, 2, 0, 5, 3, 2, 2};
  const Assignment a = min_cost_assignment(c, 3, 3);
  EXPECT_EQ(a.cost, 5);
  EXPECT_EQ(a.pairs, (Pairs{{0, 1}, {1, 0}, {2, 2}}));
  const std::vector<double> t = {4, 2, 3, 1, 0, 2, 3, 5, 2};
  const Assignment b = min_cost_assignment(t, 3, 3);
  EXPECT_EQ(b.cost, 5);
  EXPECT_EQ(b.pairs, (Pairs{{0, 1}, {1, 0}, {2, 2}}));
}

// A hand-worked rectangular case, 2 x 3 and its 3 x 2 transpose:
//   5 1 9
//   4 2 8
// taking the 1 forces row 1 onto 4 or 8 (1 + 4 = 5); otherwise row 0 takes 5 or 9 and row 1
// takes 2 (>= 7): the optimum is 5 with (0,1) (1,0).
TEST(Assignment, HandWorkedRectangular) {
  const std::vector<double> c = {5, 1, 9, 4, 2, 8};
  const Assignment a = min_cost_assignment(c, 2, 3);
  EXPECT_EQ(a.cost, 5);
  EXPECT_EQ(a.pairs, (Pairs{{0, 1}, {1, 0}}));
  const std::vector<double> t = {5, 4, 1, 2, 9, 8};
  const Assignment b = min_cost_assignment(t, 3, 2);
  EXPECT_EQ(b.cost, 5);
  EXPECT_EQ(b.pairs, (Pairs{{0, 1}, {1, 0}}));
}

// Negative entries: a 2 x 2 by hand (-5 + -3 = -8 beats -1 + -2 = -3); the hand-worked 3 x 3
// negated, whose optimum is minus the largest of the six sums listed above (11, from (0,0) (1,2)
// (2,1)); and large-magnitude mixed-sign reals (|x| < 1e6) against brute force.
TEST(Assignment, NegativeEntries) {
  const Assignment a = min_cost_assignment(std::vector<double>{-1, -5, -3, -2}, 2, 2);
  EXPECT_EQ(a.cost, -8);
  EXPECT_EQ(a.pairs, (Pairs{{0, 1}, {1, 0}}));

  const std::vector<double> neg = {-4, -1, -3, -2, 0, -5, -3, -2, -2};
  const Assignment b = min_cost_assignment(neg, 3, 3);
  EXPECT_EQ(b.cost, brute_force(neg, 3, 3));
  EXPECT_EQ(b.cost, -11);  // (0,0) (1,2) (2,1): 4 + 5 + 2
  EXPECT_EQ(b.pairs, (Pairs{{0, 0}, {1, 2}, {2, 1}}));

  std::mt19937 rng(5);
  std::uniform_real_distribution<double> big(-1e6, 1e6);
  for (auto [rows, cols] : std::vector<std::pair<int, int>>{{6, 6}, {4, 7}, {7, 4}}) {
    std::vector<double> c(rows * cols);
    for (double& x : c) x = big(rng);
    Pairs pairs;
    AssignmentSolver solver;
    const double cost = solver.solve(c, rows, cols, &pairs);
    EXPECT_NEAR(cost, brute_force(c, rows, cols), 1e-6);  // sums of ~1e6: relative 1e-12
    expect_valid(c, rows, cols, pairs, cost);
  }
}

// Determinism: the same tie-heavy input solved twice by one solver, by a fresh solver, after a
// different-size solve in between, and by the free function gives identical pairs every time.
// A constant matrix (every assignment optimal) gives the diagonal, in either orientation.
TEST(Assignment, DeterministicUnderTies) {
  std::mt19937 rng(11);
  AssignmentSolver solver;
  for (auto [rows, cols] : std::vector<std::pair<int, int>>{{8, 8}, {5, 9}, {9, 5}, {30, 30}}) {
    const auto c = random_matrix(rng, rows, cols, Costs::kSmallInts);
    Pairs first, second, third, other;
    const double cost1 = solver.solve(c, rows, cols, &first);
    const double cost2 = solver.solve(c, rows, cols, &second);
    const auto filler = random_matrix(rng, 13, 11, Costs::kReals);
    solver.solve(filler, 13, 11, &other);
    const double cost3 = solver.solve(c, rows, cols, &third);
    EXPECT_EQ(first, second);
    EXPECT_EQ(first, third);
    EXPECT_EQ(cost1, cost2);
    EXPECT_EQ(cost1, cost3);
    AssignmentSolver fresh;
    Pairs fourth;
    EXPECT_EQ(fresh.solve(c, rows, cols, &fourth), cost1);
    EXPECT_EQ(first, fourth);
    EXPECT_EQ(min_cost_assignment(c, rows, cols).pairs, first);
  }
  for (auto [rows, cols] : std::vector<std::pair<int, int>>{{4, 4}, {3, 6}, {6, 3}}) {
    const std::vector<double> c(rows * cols, 2.5);
    const Assignment a = min_cost_assignment(c, rows, cols);
    EXPECT_EQ(a.cost, 2.5 * std::min(rows, cols));
    Pairs diagonal;
    for (int k = 0; k < std::min(rows, cols); ++k) diagonal.emplace_back(k, k);
    EXPECT_EQ(a.pairs, diagonal);
  }
}

// Once the solver has seen the largest size and the caller's pairs vector has grown, further
// solves (double and float, any size up to that, either orientation) allocate nothing (counted
// by the replaced global operator new, which does see the warm-up solve allocate).
TEST(Assignment, ReuseAllocatesNothing) {
  std::mt19937 rng(17);
  std::vector<std::vector<double>> mats;
  std::vector<std::vector<float>> fmats;
  const std::vector<std::pair<int, int>> shapes = {{30, 30}, {8, 8}, {5, 12}, {12, 5}, {1, 1}};
  for (auto [rows, cols] : shapes) {
    mats.push_back(random_matrix(rng, rows, cols, Costs::kReals));
    fmats.emplace_back(mats.back().begin(), mats.back().end());
  }
  AssignmentSolver solver;
  Pairs pairs;
  const long start = g_allocations.load();
  solver.solve(mats[0], 30, 30, &pairs);  // warm-up at the largest size
  const long before = g_allocations.load();
  EXPECT_GT(before, start) << "the counter sees the first solve's scratch allocations";
  double sink = 0;
  for (int rep = 0; rep < 3; ++rep)
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      sink += solver.solve(mats[k], shapes[k].first, shapes[k].second, &pairs);
      sink +=
          solver.solve(std::span<const float>(fmats[k]), shapes[k].first, shapes[k].second, &pairs);
      sink += solver.solve(mats[k], shapes[k].first, shapes[k].second);
    }
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_GT(sink, 0);
}

// Outside the contract (NaN or infinite entries) the call still returns, with a valid injection;
// and an infinite entry that can be avoided is avoided.
TEST(Assignment, NonFiniteEntriesStillGiveAnInjection) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::mt19937 rng(23);
  AssignmentSolver solver;
  Pairs pairs;
  for (double bad : {nan, inf, -inf}) {
    for (auto [rows, cols] : std::vector<std::pair<int, int>>{{4, 4}, {3, 6}, {6, 3}, {1, 1}}) {
      auto c = random_matrix(rng, rows, cols, Costs::kReals);
      for (std::size_t k = 0; k < c.size(); k += 2) c[k] = bad;
      solver.solve(c, rows, cols, &pairs);
      ASSERT_EQ(pairs.size(), static_cast<std::size_t>(std::min(rows, cols)));
      std::vector<bool> row_used(rows, false), col_used(cols, false);
      for (auto [r, col] : pairs) {
        ASSERT_TRUE(r >= 0 && r < rows && col >= 0 && col < cols);
        ASSERT_FALSE(row_used[r]);
        ASSERT_FALSE(col_used[col]);
        row_used[r] = col_used[col] = true;
      }
    }
  }
  const std::vector<double> c = {inf, 1, 2, inf};
  EXPECT_EQ(solver.solve(c, 2, 2, &pairs), 3);
  EXPECT_EQ(pairs, (Pairs{{0, 1}, {1, 0}}));
}

// A costs span whose size is not rows * cols, or a negative dimension, is a caller bug and
// throws std::invalid_argument.
TEST(Assignment, RejectsInconsistentShape) {
  AssignmentSolver solver;
  const std::vector<double> c(6, 1.0);
  EXPECT_THROW(solver.solve(c, 2, 2), std::invalid_argument);
  EXPECT_THROW(solver.solve(c, -2, -3), std::invalid_argument);
  EXPECT_THROW(min_cost_assignment(c, 3, 3), std::invalid_argument);
  EXPECT_NO_THROW(solver.solve(c, 3, 2));
}

}  // namespace
}  // namespace reebdex
