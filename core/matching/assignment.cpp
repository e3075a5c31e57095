// Shortest augmenting path assignment with potentials; see assignment.h.
//
// Invariants between phases (working orientation, n <= m): every reduced cost
// c(i,j) - u[i] - v[j] of an inserted row i is >= 0, it is 0 on matched edges, v[j] <= 0 for every
// column and v[j] == 0 for free columns. These are the complementary slackness conditions of the
// rectangular assignment LP, so the final matching is optimal.
//
// A phase inserts row r0: a Dijkstra search from r0 in which a column j is reached at distance
// dist[j] (reduced cost of the path r0 -> ... -> j), and a matched column leads on to its row at
// the same distance (matched edges cost 0). The first column found free ends the search at
// distance mu; then u and v of the scanned rows and columns move by mu - dist (keeping the
// invariants) and the path is flipped. Only r0's outgoing reduced costs can be negative (its
// u[r0] = 0 is not yet feasible), which Dijkstra tolerates: they all share the first step.
#include "core/matching/assignment.h"

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace reebdex {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_shape(std::size_t size, int rows, int cols) {
  if (rows < 0 || cols < 0 ||
      size != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols))
    throw std::invalid_argument("min_cost_assignment: " + std::to_string(size) + " costs for a " +
                                std::to_string(rows) + " x " + std::to_string(cols) + " matrix");
}

}  // namespace

template <class T, bool kTransposed>
double AssignmentSolver::run(const T* costs, int rows, int cols,
                             std::vector<std::pair<int, int>>* pairs) {
  // Working row i, column j is the input's (i, j), or (j, i) when transposed.
  const int n = kTransposed ? cols : rows;
  const int m = kTransposed ? rows : cols;
  const auto cost = [costs, cols](int i, int j) -> double {
    return static_cast<double>(kTransposed ? costs[static_cast<std::size_t>(j) * cols + i]
                                           : costs[static_cast<std::size_t>(i) * cols + j]);
  };

  u_.assign(n, 0.0);
  v_.assign(m, 0.0);
  dist_.resize(m);
  pred_.resize(m);
  row_of_col_.assign(m, -1);
  col_of_row_.assign(n, -1);
  unscanned_.resize(m);
  scanned_.resize(m);
  double* const u = u_.data();
  double* const v = v_.data();
  double* const dist = dist_.data();
  int* const pred = pred_.data();
  int* const row_of_col = row_of_col_.data();
  int* const col_of_row = col_of_row_.data();
  int* const unscanned = unscanned_.data();
  int* const scanned = scanned_.data();

  for (int r0 = 0; r0 < n; ++r0) {
    // The next column to scan is the nearest unscanned one, the first in unscanned[] (which stays
    // in increasing column order) on a tie. The selections below are written without branches:
    // on random costs their outcomes are unpredictable, and this form measured 1.5-1.9x faster
    // than if/else (for 5 x 5 to 13 x 13).
    int best = -1;
    double lowest = kInf;

    // Scan r0 (u[r0] == 0): every column is reached from it for a start, so pred[] always points
    // at a row of this phase's search tree, whatever the costs.
    for (int j = 0; j < m; ++j) {
      const double d = cost(r0, j) - v[j];
      unscanned[j] = j;
      dist[j] = d;
      pred[j] = r0;
      const bool lower = d < lowest;
      lowest = lower ? d : lowest;
      best = lower ? j : best;
    }

    int remaining = m;
    int num_scanned = 0;  // matched columns scanned (the sink is not counted)
    int sink;
    for (;;) {
      if (best < 0) best = 0;  // only with NaN / infinite costs; a free column is always left
      const int j = unscanned[best];
      if (row_of_col[j] < 0) {
        sink = j;
        break;
      }
      scanned[num_scanned++] = j;
      const double mu = dist[j];
      const int i = row_of_col[j];
      const double offset = mu - u[i];
      const int gap = best;  // j leaves unscanned[] during this scan, the rest moving down one
      --remaining;
      best = -1;
      lowest = kInf;
      const auto visit = [&](int k, int jj) {
        const double d = offset + cost(i, jj) - v[jj];
        const double old_d = dist[jj];
        const int keep = -static_cast<int>(!(d < old_d));  // all ones: keep the old path
        const double dj = d < old_d ? d : old_d;
        dist[jj] = dj;
        pred[jj] = (pred[jj] & keep) | (i & ~keep);
        const bool lower = dj < lowest;
        lowest = lower ? dj : lowest;
        best = lower ? k : best;
      };
      for (int k = 0; k < gap; ++k) visit(k, unscanned[k]);
      for (int k = gap; k < remaining; ++k) {
        const int jj = unscanned[k + 1];
        unscanned[k] = jj;
        visit(k, jj);
      }
    }

    // Potentials of the scanned columns and their rows (the sink's would move by mu - mu = 0).
    const double mu = dist[sink];
    u[r0] += mu;
    for (int k = 0; k < num_scanned; ++k) {
      const int j = scanned[k];
      const double delta = mu - dist[j];
      v[j] -= delta;
      u[row_of_col[j]] += delta;
    }

    // Flip the path sink <- pred row <- its previous column ... <- r0.
    for (int j = sink;;) {
      const int i = pred[j];
      row_of_col[j] = i;
      std::swap(col_of_row[i], j);
      if (i == r0) break;
    }
  }

  if (pairs) pairs->clear();
  double total = 0;
  if constexpr (kTransposed) {
    // Input rows are the working columns; the matched ones, in order.
    for (int r = 0; r < rows; ++r) {
      const int c = row_of_col[r];
      if (c < 0) continue;
      total += static_cast<double>(costs[static_cast<std::size_t>(r) * cols + c]);
      if (pairs) pairs->emplace_back(r, c);
    }
  } else {
    for (int r = 0; r < rows; ++r) {
      const int c = col_of_row[r];
      total += static_cast<double>(costs[static_cast<std::size_t>(r) * cols + c]);
      if (pairs) pairs->emplace_back(r, c);
    }
  }
  return total;
}

template <class T>
bool AssignmentSolver::cheapest_columns(const T* costs, int rows, int cols,
                                        std::vector<std::pair<int, int>>* pairs, double& total) {
  if (rows == 0 || rows > cols) return false;
  taken_.assign(std::size_t(cols), 0);
  col_of_row_.resize(std::size_t(rows));
  for (int r = 0; r < rows; ++r) {
    const T* row = costs + std::size_t(r) * std::size_t(cols);
    int best = 0;
    bool strict = true;
    for (int c = 1; c < cols; ++c) {
      if (row[c] < row[best]) {
        best = c;
        strict = true;
      } else if (row[c] == row[best]) {
        strict = false;
      }
    }
    if (!strict || taken_[std::size_t(best)] || !(row[best] == row[best])) return false;  // NaN
    taken_[std::size_t(best)] = 1;
    col_of_row_[std::size_t(r)] = best;
  }
  if (pairs) pairs->clear();
  total = 0;
  for (int r = 0; r < rows; ++r) {
    const int c = col_of_row_[std::size_t(r)];
    total += static_cast<double>(costs[std::size_t(r) * std::size_t(cols) + std::size_t(c)]);
    if (pairs) pairs->emplace_back(r, c);
  }
  return true;
}

double AssignmentSolver::solve(std::span<const double> costs, int rows, int cols,
                               std::vector<std::pair<int, int>>* pairs) {
  check_shape(costs.size(), rows, cols);
  if (double total = 0; cheapest_columns(costs.data(), rows, cols, pairs, total)) return total;
  return rows <= cols ? run<double, false>(costs.data(), rows, cols, pairs)
                      : run<double, true>(costs.data(), rows, cols, pairs);
}

double AssignmentSolver::solve(std::span<const float> costs, int rows, int cols,
                               std::vector<std::pair<int, int>>* pairs) {
  check_shape(costs.size(), rows, cols);
  if (double total = 0; cheapest_columns(costs.data(), rows, cols, pairs, total)) return total;
  return rows <= cols ? run<float, false>(costs.data(), rows, cols, pairs)
                      : run<float, true>(costs.data(), rows, cols, pairs);
}

Assignment min_cost_assignment(std::span<const double> costs, int rows, int cols) {
  Assignment result;
  AssignmentSolver solver;
  result.cost = solver.solve(costs, rows, cols, &result.pairs);
  return result;
}

Assignment min_cost_assignment(std::span<const float> costs, int rows, int cols) {
  Assignment result;
  AssignmentSolver solver;
  result.cost = solver.solve(costs, rows, cols, &result.pairs);
  return result;
}

}  // namespace reebdex
