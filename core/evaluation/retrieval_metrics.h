// Retrieval quality of a distance matrix over a labelled set (docs/matching.md, Retrieval
// metrics): leave-one-out, every model is a query against all the others; nearest neighbour, first
// and second tier, E-measure, DCG and the interpolated precision-recall curve, as in the Princeton
// Shape Benchmark.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

struct RetrievalScores {  // fractions in [0, 1], averaged over queries
  double nearest_neighbour = 0, first_tier = 0, second_tier = 0, e_measure = 0, dcg = 0;
};

struct ClassScores {
  std::string label;
  int size = 0;  // members of the class, all of them queries
  RetrievalScores scores;
};

struct Confusion {  // wrong first results
  std::string query_label, result_label;
  int count = 0;
};

struct PrecisionRecallPoint {
  double recall, precision;
};

// Number of recall levels of RetrievalEvaluation::precision_recall: 0, 0.05, ..., 1.
constexpr int kPrecisionRecallLevels = 21;

struct RetrievalEvaluation {
  RetrievalScores mean;                    // over all evaluated queries
  std::vector<RetrievalScores> per_query;  // in input order, one per model; zeros if skipped
  std::vector<ClassScores> per_class;      // sorted by label; classes of one member left out
  // Wrong nearest neighbours grouped by (query class, result class), most frequent first, ties by
  // query label then result label.
  std::vector<Confusion> confusions;
  // Mean interpolated precision at recall 0, 0.05, ..., 1 (kPrecisionRecallLevels points).
  std::vector<PrecisionRecallPoint> precision_recall;
  // A query whose class has a single member has nothing to find: it is skipped (not counted in
  // mean, per_class, confusions or precision_recall), though it still appears, as a miss, in the
  // ranked lists of the other queries. queries + skipped_queries = number of models.
  int queries = 0, skipped_queries = 0;
  std::vector<int> skipped;  // indices of the skipped queries, increasing
};

// Leave-one-out over n models: distances is n*n row-major (distances[i*n+j] = d(query i, model j);
// need not be symmetric; the diagonal is ignored). Query i ranks every j != i by increasing
// distance, ties broken by smaller j. Labels: n strings.
// Errors: "distances_invalid" if distances.size() is not a perfect square or an off-diagonal
// distance is NaN (infinities are allowed and rank last); "labels_mismatch" if labels.size() is
// not the side of the matrix.
Result<RetrievalEvaluation> evaluate_retrieval(std::span<const double> distances,
                                               const std::vector<std::string>& labels);

}  // namespace reebdex
