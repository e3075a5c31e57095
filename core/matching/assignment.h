// Minimum-cost assignment (the linear sum assignment problem) on small dense rectangular cost
// matrices, for matching the charts of two shapes (docs/matching.md, Model distance).
//
// The solver is the shortest augmenting path method with dual potentials (Jonker & Volgenant
// 1987; the rectangular form as described by Crouse 2016, "On implementing 2D rectangular
// assignment algorithms"): the shorter side is taken as the rows and its rows are inserted one
// at a time; for each, a Dijkstra search over the columns on reduced costs c(i,j) - u(i) - v(j)
// finds the cheapest path of alternating unmatched / matched edges to a free column, the
// potentials are updated so that every reduced cost stays >= 0 and matched edges stay at 0, and
// the path is flipped. O(n^2 m) for n = min(rows, cols), m = max(rows, cols).
//
// Any finite costs work, negative ones included (magnitudes far below DBL_MAX: the solver forms
// differences and sums of entries). With NaN or infinite entries the call still returns a valid
// injection, but which one is unspecified. Floats are read as doubles; all arithmetic is double.
//
// Ties are resolved by a fixed rule (rows of the shorter side inserted in index order; among
// equally near columns the search takes the lowest-numbered), so the same input always gives the
// same pairs, on every run and across AssignmentSolver reuse; a constant matrix gives the diagonal
// pairs (k, k).
//
// Speed (random float costs, one reused solver, g++ -O3, AMD EPYC, shared machine): about 0.16 us
// for 5 x 5, 0.4 us for 8 x 8, 1 us for 13 x 13, 6 us for 30 x 30.
//
// AssignmentSolver keeps its scratch arrays between calls: once it has seen the largest size, a
// solve() into a caller's reused pairs vector allocates nothing.
#pragma once

#include <span>
#include <utility>
#include <vector>

namespace reebdex {

struct Assignment {
  double cost = 0;                         // sum of the matched entries
  std::vector<std::pair<int, int>> pairs;  // (row, column), sorted by row; min(rows, cols) pairs
};

class AssignmentSolver {
 public:
  // `costs` is the rows x cols matrix, row-major (costs[r * cols + c]); costs.size() must equal
  // rows * cols and rows, cols must be >= 0 (else std::invalid_argument). Matches min(rows, cols)
  // pairs, each row and column at most once, minimising the summed cost; returns that sum (of the
  // entries as doubles, added in row order). If `pairs` is given it is cleared and receives the
  // (row, column) pairs sorted by row. rows == 0 or cols == 0 gives 0 and no pairs.
  double solve(std::span<const double> costs, int rows, int cols,
               std::vector<std::pair<int, int>>* pairs = nullptr);
  double solve(std::span<const float> costs, int rows, int cols,
               std::vector<std::pair<int, int>>* pairs = nullptr);

 private:
  template <class T, bool kTransposed>
  double run(const T* costs, int rows, int cols, std::vector<std::pair<int, int>>* pairs);
  // When rows <= cols and each row has one strictly cheapest column, no two rows the same, those
  // pairs are the one optimal assignment: writes them and their sum (in row order) and returns
  // true without a search. Near-identical shapes, the bulk of a ranking's refinements, are so.
  template <class T>
  bool cheapest_columns(const T* costs, int rows, int cols, std::vector<std::pair<int, int>>* pairs,
                        double& total);

  // Working problem: n rows (the shorter side), m columns (the longer side).
  std::vector<double> u_;        // row potentials, n
  std::vector<double> v_;        // column potentials, m
  std::vector<double> dist_;     // Dijkstra distance to each column in the current phase, m
  std::vector<int> pred_;        // row from which each column was last reached, m
  std::vector<int> row_of_col_;  // matched row of each column or -1, m
  std::vector<int> col_of_row_;  // matched column of each row or -1, n
  std::vector<int> unscanned_;   // columns not yet scanned in this phase, in increasing order, m
  std::vector<int> scanned_;     // matched columns scanned in this phase, in scan order, m
  std::vector<char> taken_;      // columns already some row's cheapest, m (cheapest_columns)
};

// One-off convenience: the same as AssignmentSolver::solve with a fresh solver.
Assignment min_cost_assignment(std::span<const double> costs, int rows, int cols);
Assignment min_cost_assignment(std::span<const float> costs, int rows, int cols);

}  // namespace reebdex
