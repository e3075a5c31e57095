// Retrieval metrics (docs/matching.md) on small hand-made distance matrices, their scores worked
// out by hand in the comments. Notation: for a query of class C, n = |C| (itself included),
// m = n - 1 relevant results; "hits at ranks a, b" are the 1-based ranks of the members of C in its
// list.
// Closed forms used throughout, with lists shorter than 32 (so every hit is within the first 32):
//   E with m = 1 (one hit): P = 1/32, R = 1, E = 2PR/(P+R) = (2/32)/(33/32) = 2/33;
//   E with m = 2 (two hits): P = 2/32, R = 1, E = (4/32)/(34/32) = 2/17;
//   DCG ideal: m = 1 -> 1; m = 2 -> 1 + 1/log2(2) = 2.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/evaluation/retrieval_metrics.h"

namespace reebdex {
namespace {

const double kInvLog2Of3 = 1 / std::log2(3.0);  // 0.6309297536

// Row i gives the ranking of query i: d(i, rankings[i][r]) = r + 1; the diagonal is 0.
std::vector<double> from_rankings(const std::vector<std::vector<int>>& rankings) {
  const std::size_t n = rankings.size();
  std::vector<double> d(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(rankings[i].size(), n - 1) << "row " << i;
    for (std::size_t r = 0; r < rankings[i].size(); ++r) d[i * n + rankings[i][r]] = double(r + 1);
  }
  return d;
}

// d(i, j) = |x_i - x_j|: points on a line.
std::vector<double> from_positions(const std::vector<double>& x) {
  const std::size_t n = x.size();
  std::vector<double> d(n * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) d[i * n + j] = std::abs(x[i] - x[j]);
  }
  return d;
}

RetrievalEvaluation evaluate(const std::vector<double>& d, const std::vector<std::string>& labels) {
  Result<RetrievalEvaluation> r = evaluate_retrieval(d, labels);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().code + ": " + r.error().message);
  return r.ok() ? std::move(r).value() : RetrievalEvaluation{};
}

void expect_scores(const RetrievalScores& s, double nn, double ft, double st, double e, double dcg,
                   const std::string& what) {
  EXPECT_NEAR(s.nearest_neighbour, nn, 1e-12) << what;
  EXPECT_NEAR(s.first_tier, ft, 1e-12) << what;
  EXPECT_NEAR(s.second_tier, st, 1e-12) << what;
  EXPECT_NEAR(s.e_measure, e, 1e-12) << what;
  EXPECT_NEAR(s.dcg, dcg, 1e-12) << what;
}

void expect_curve(const std::vector<PrecisionRecallPoint>& curve,
                  const std::vector<double>& precision) {
  ASSERT_EQ(curve.size(), 21u);
  ASSERT_EQ(precision.size(), 21u);
  for (int k = 0; k <= 20; ++k) {
    EXPECT_NEAR(curve[k].recall, k * 0.05, 1e-12) << "level " << k;
    EXPECT_NEAR(curve[k].precision, precision[k], 1e-12) << "recall " << k * 0.05;
  }
}

TEST(RetrievalMetrics, PerfectMatrix) {
  // Classes A = {0,1,2}, B = {3,4,5}; distance 1 within a class, 5 across. Every query (n = 3,
  // m = 2) has its two class-mates at ranks 1 and 2:
  //   NN = 1; FT = 2/2 = 1; ST = 2/2 = 1; E = 2/17 (only 5 results, P = 2/32 however good);
  //   DCG = (1 + 1/log2(2)) / 2 = 2/2 = 1.
  //   PR: precision 1 at recall 0.5 and 1 -> interpolated precision 1 at all 21 levels.
  const std::vector<std::string> labels = {"A", "A", "A", "B", "B", "B"};
  std::vector<double> d(36);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) d[i * 6 + j] = labels[i] == labels[j] ? 1.0 : 5.0;
  }
  const RetrievalEvaluation e = evaluate(d, labels);
  EXPECT_EQ(e.queries, 6);
  EXPECT_EQ(e.skipped_queries, 0);
  EXPECT_TRUE(e.skipped.empty());
  ASSERT_EQ(e.per_query.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    expect_scores(e.per_query[i], 1, 1, 1, 2.0 / 17, 1, "query " + std::to_string(i));
  }
  expect_scores(e.mean, 1, 1, 1, 2.0 / 17, 1, "mean");
  ASSERT_EQ(e.per_class.size(), 2u);
  EXPECT_EQ(e.per_class[0].label, "A");
  EXPECT_EQ(e.per_class[0].size, 3);
  EXPECT_EQ(e.per_class[1].label, "B");
  EXPECT_EQ(e.per_class[1].size, 3);
  expect_scores(e.per_class[0].scores, 1, 1, 1, 2.0 / 17, 1, "class A");
  expect_scores(e.per_class[1].scores, 1, 1, 1, 2.0 / 17, 1, "class B");
  EXPECT_TRUE(e.confusions.empty());
  expect_curve(e.precision_recall, std::vector<double>(21, 1.0));
}

TEST(RetrievalMetrics, WorstCaseMatrix) {
  // Same classes, distance 9 within a class and 1 across: every query (n = 3, m = 2) first gets
  // the three others (ties in index order), then its class-mates: hits at ranks 4 and 5.
  //   NN = 0; FT: first 2 -> 0 hits -> 0; ST: first 4 -> 1 hit -> 1/2;
  //   E = 2/17 (both hits are within the first 32 anyway);
  //   DCG = (1/log2(4) + 1/log2(5)) / 2 = (0.5 + 0.4306766) / 2 = 0.4653383.
  //   PR: precision 1/4 at recall 0.5, 2/5 at recall 1 -> interpolated max(1/4, 2/5) = 0.4 at
  //   recall <= 0.5 and 0.4 above: 0.4 everywhere.
  //   Confusions: A queries' first result is 3 (B), B queries' is 0 (A): (A,B) 3, (B,A) 3, the
  //   tie in count ordered by label.
  const std::vector<std::string> labels = {"A", "A", "A", "B", "B", "B"};
  std::vector<double> d(36);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) d[i * 6 + j] = labels[i] == labels[j] ? 9.0 : 1.0;
  }
  const RetrievalEvaluation e = evaluate(d, labels);
  const double dcg = (0.5 + 1 / std::log2(5.0)) / 2;
  EXPECT_NEAR(dcg, 0.4653383, 1e-7);
  for (int i = 0; i < 6; ++i) {
    expect_scores(e.per_query[i], 0, 0, 0.5, 2.0 / 17, dcg, "query " + std::to_string(i));
  }
  expect_scores(e.mean, 0, 0, 0.5, 2.0 / 17, dcg, "mean");
  ASSERT_EQ(e.confusions.size(), 2u);
  EXPECT_EQ(e.confusions[0].query_label, "A");
  EXPECT_EQ(e.confusions[0].result_label, "B");
  EXPECT_EQ(e.confusions[0].count, 3);
  EXPECT_EQ(e.confusions[1].query_label, "B");
  EXPECT_EQ(e.confusions[1].result_label, "A");
  EXPECT_EQ(e.confusions[1].count, 3);
  expect_curve(e.precision_recall, std::vector<double>(21, 0.4));
}

TEST(RetrievalMetrics, TiesAreBrokenBySmallerIndex) {
  // All distances 0: every query ranks the others by index. Labels A, B, A, B (n = 2, m = 1).
  //   query 0 (A): ranking 1,2,3 = B,A,B -> hit at rank 2: NN 0, FT 0, ST (first 2) 1, E 2/33,
  //                DCG = (1/log2(2)) / 1 = 1.
  //   query 1 (B): ranking 0,2,3 = A,A,B -> hit at rank 3: NN 0, FT 0, ST 0, E 2/33,
  //                DCG = 1/log2(3) = 0.6309298.
  //   query 2 (A): ranking 0,1,3 = A,B,B -> hit at rank 1: NN 1, FT 1, ST 1, E 2/33, DCG 1.
  //   query 3 (B): ranking 0,1,2 = A,B,A -> hit at rank 2: NN 0, FT 0, ST 1, E 2/33, DCG 1.
  //   mean: NN 1/4, FT 1/4, ST 3/4, E 2/33, DCG (3 + 0.6309298)/4 = 0.9077324.
  //   confusions: q0 -> 1 (A,B); q1 -> 0 (B,A); q3 -> 0 (B,A): (B,A) 2, then (A,B) 1.
  //   PR (one hit each, at recall 1): precisions 1/2, 1/3, 1, 1/2 -> mean 7/12 at every level.
  // Breaking ties by larger index instead would give other values, e.g. query 1 the ranking
  // 3,2,0 (hit at rank 1, NN 1) and query 2 the ranking 3,1,0 (hit at rank 3, NN 0).
  const std::vector<std::string> labels = {"A", "B", "A", "B"};
  const RetrievalEvaluation e = evaluate(std::vector<double>(16, 0.0), labels);
  expect_scores(e.per_query[0], 0, 0, 1, 2.0 / 33, 1, "query 0");
  expect_scores(e.per_query[1], 0, 0, 0, 2.0 / 33, kInvLog2Of3, "query 1");
  expect_scores(e.per_query[2], 1, 1, 1, 2.0 / 33, 1, "query 2");
  expect_scores(e.per_query[3], 0, 0, 1, 2.0 / 33, 1, "query 3");
  expect_scores(e.mean, 0.25, 0.25, 0.75, 2.0 / 33, (3 + kInvLog2Of3) / 4, "mean");
  EXPECT_NEAR(e.mean.dcg, 0.9077324, 1e-7);
  ASSERT_EQ(e.confusions.size(), 2u);
  EXPECT_EQ(e.confusions[0].query_label, "B");
  EXPECT_EQ(e.confusions[0].result_label, "A");
  EXPECT_EQ(e.confusions[0].count, 2);
  EXPECT_EQ(e.confusions[1].query_label, "A");
  EXPECT_EQ(e.confusions[1].result_label, "B");
  EXPECT_EQ(e.confusions[1].count, 1);
  expect_curve(e.precision_recall, std::vector<double>(21, 7.0 / 12));
}

TEST(RetrievalMetrics, RowsAreQueriesOfAnAsymmetricMatrixAndTheDiagonalIsIgnored) {
  // Labels A, A, B, B (n = 2, m = 1). Rows (query i, distances to models 0..3; diagonal -100,
  // which would rank every model first for itself if it were not ignored):
  //   row 0: -100  5  1  2   -> ranking 2,3,1: hit at rank 3: NN 0, FT 0, ST 0, DCG 1/log2(3)
  //   row 1:    1 -100 5  5  -> ranking 0,2,3: hit at rank 1: NN 1, FT 1, ST 1, DCG 1
  //   row 2:    3  3 -100 1  -> ranking 3,0,1: hit at rank 1: NN 1, FT 1, ST 1, DCG 1
  //   row 3:    1  2  4 -100 -> ranking 0,1,2: hit at rank 3: NN 0, FT 0, ST 0, DCG 1/log2(3)
  //   E = 2/33 for all. Mean: NN 1/2, FT 1/2, ST 1/2, DCG (2 + 2 * 0.6309298)/4 = 0.8154649.
  // Reading columns instead (d(j, 0) for query 0: 1, 3, 1 -> ranking 1,3,2) would give query 0
  // a hit at rank 1.
  const std::vector<double> d = {
      -100, 5,    1,    2,     //
      1,    -100, 5,    5,     //
      3,    3,    -100, 1,     //
      1,    2,    4,    -100,  //
  };
  const RetrievalEvaluation e = evaluate(d, {"A", "A", "B", "B"});
  expect_scores(e.per_query[0], 0, 0, 0, 2.0 / 33, kInvLog2Of3, "query 0");
  expect_scores(e.per_query[1], 1, 1, 1, 2.0 / 33, 1, "query 1");
  expect_scores(e.per_query[2], 1, 1, 1, 2.0 / 33, 1, "query 2");
  expect_scores(e.per_query[3], 0, 0, 0, 2.0 / 33, kInvLog2Of3, "query 3");
  expect_scores(e.mean, 0.5, 0.5, 0.5, 2.0 / 33, (2 + 2 * kInvLog2Of3) / 4, "mean");
  EXPECT_NEAR(e.mean.dcg, 0.8154649, 1e-7);
  // per class: A = queries 0, 1; B = queries 2, 3.
  ASSERT_EQ(e.per_class.size(), 2u);
  expect_scores(e.per_class[0].scores, 0.5, 0.5, 0.5, 2.0 / 33, (1 + kInvLog2Of3) / 2, "A");
  expect_scores(e.per_class[1].scores, 0.5, 0.5, 0.5, 2.0 / 33, (1 + kInvLog2Of3) / 2, "B");
}

TEST(RetrievalMetrics, NaNOnTheDiagonalIsIgnored) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const RetrievalEvaluation e = evaluate({nan, 1, 2, nan}, {"A", "A"});
  // Each query has one result, its class-mate: all scores 1 except E = 2/33.
  expect_scores(e.mean, 1, 1, 1, 2.0 / 33, 1, "mean");
}

TEST(RetrievalMetrics, ClassOfOneMemberIsSkipped) {
  // Points on a line: 0:A at 0, 1:A at 1, 2:B at 10, 3:B at 13, 4:C at 11.5 (C alone).
  //   query 0 (A): d = -, 1, 10, 13, 11.5 -> ranking 1,2,4,3: hit at rank 1: all 1, E 2/33.
  //   query 1 (A): d = 1, -, 9, 12, 10.5 -> ranking 0,...: hit at rank 1: all 1, E 2/33.
  //   query 2 (B): d = 10, 9, -, 3, 1.5 -> ranking 4,3,...: hit at rank 2:
  //                NN 0, FT 0, ST 1, E 2/33, DCG 1/log2(2) / 1 = 1.
  //   query 3 (B): d = 13, 12, 3, -, 1.5 -> ranking 4,2,...: hit at rank 2: same as query 2.
  //   query 4 (C): n = 1, nothing to find: skipped (per_query zeros), yet it is the wrong first
  //                result of both B queries: confusion (B,C) 2.
  //   mean over the 4 queries: NN 1/2, FT 1/2, ST 1, E 2/33, DCG 1.
  //   per class: A (2): 1, 1, 1, 2/33, 1; B (2): 0, 0, 1, 2/33, 1; no entry for C.
  //   PR: one hit each at recall 1 with precision 1, 1, 1/2, 1/2 -> 3/4 at every level.
  const RetrievalEvaluation e =
      evaluate(from_positions({0, 1, 10, 13, 11.5}), {"A", "A", "B", "B", "C"});
  EXPECT_EQ(e.queries, 4);
  EXPECT_EQ(e.skipped_queries, 1);
  EXPECT_EQ(e.skipped, std::vector<int>{4});
  ASSERT_EQ(e.per_query.size(), 5u);
  expect_scores(e.per_query[0], 1, 1, 1, 2.0 / 33, 1, "query 0");
  expect_scores(e.per_query[1], 1, 1, 1, 2.0 / 33, 1, "query 1");
  expect_scores(e.per_query[2], 0, 0, 1, 2.0 / 33, 1, "query 2");
  expect_scores(e.per_query[3], 0, 0, 1, 2.0 / 33, 1, "query 3");
  expect_scores(e.per_query[4], 0, 0, 0, 0, 0, "skipped query 4");
  expect_scores(e.mean, 0.5, 0.5, 1, 2.0 / 33, 1, "mean");
  ASSERT_EQ(e.per_class.size(), 2u);
  EXPECT_EQ(e.per_class[0].label, "A");
  EXPECT_EQ(e.per_class[0].size, 2);
  expect_scores(e.per_class[0].scores, 1, 1, 1, 2.0 / 33, 1, "class A");
  EXPECT_EQ(e.per_class[1].label, "B");
  EXPECT_EQ(e.per_class[1].size, 2);
  expect_scores(e.per_class[1].scores, 0, 0, 1, 2.0 / 33, 1, "class B");
  ASSERT_EQ(e.confusions.size(), 1u);
  EXPECT_EQ(e.confusions[0].query_label, "B");
  EXPECT_EQ(e.confusions[0].result_label, "C");
  EXPECT_EQ(e.confusions[0].count, 2);
  expect_curve(e.precision_recall, std::vector<double>(21, 0.75));
}

TEST(RetrievalMetrics, AllClassesOfOneMemberLeaveNothingToScore) {
  const RetrievalEvaluation e = evaluate(from_positions({0, 1, 2}), {"A", "B", "C"});
  EXPECT_EQ(e.queries, 0);
  EXPECT_EQ(e.skipped_queries, 3);
  EXPECT_EQ(e.skipped, (std::vector<int>{0, 1, 2}));
  expect_scores(e.mean, 0, 0, 0, 0, 0, "mean");
  EXPECT_TRUE(e.per_class.empty());
  EXPECT_TRUE(e.confusions.empty());
  expect_curve(e.precision_recall, std::vector<double>(21, 0.0));
}

TEST(RetrievalMetrics, EmptySetIsValid) {
  const RetrievalEvaluation e = evaluate({}, {});
  EXPECT_EQ(e.queries, 0);
  EXPECT_EQ(e.skipped_queries, 0);
  EXPECT_TRUE(e.per_query.empty());
  EXPECT_EQ(e.precision_recall.size(), 21u);
}

TEST(RetrievalMetrics, EMeasureCountsOnlyTheFirst32AndDividesBy32) {
  // Fewer than 32 results: 3 models A, A, B; query 0 ranks 1 first: P = 1/32 (not 1/2, the
  // list being 2 long), R = 1 -> E = 2/33 = 0.0606; query 2 (B) is alone and skipped.
  {
    const RetrievalEvaluation e = evaluate(from_positions({0, 1, 5}), {"A", "A", "B"});
    EXPECT_NEAR(e.per_query[0].e_measure, 2.0 / 33, 1e-12);
    EXPECT_NEAR(e.per_query[0].e_measure, 0.0606061, 1e-7);
  }
  // More than 32 results: 36 models, all distances 0 (ranking by index); A = 0..4 (n = 5),
  // B = 5..35 (n = 31).
  //   query 0 (A, m = 4): ranking 1,2,...: hits at ranks 1-4, all within 32: P = 4/32, R = 1,
  //     E = 2 (1/8)(1) / (1/8 + 1) = (1/4)/(9/8) = 2/9.
  //   query 5 (B, m = 30): ranking 0..4, 6..35: the first 32 are 0..4 (5 misses) and 6..32 (27
  //     hits): P = 27/32, R = 27/30 = 9/10, E = 2 (27/32)(9/10) / (27/32 + 9/10)
  //     = (243/160) / (279/160) = 27/31. FT: first 30 = 0..4, 6..30 -> 25 hits -> 25/30;
  //     ST: first 60 = all 35 -> 30 hits -> 1.
  //   query 35 (B): the first 32 are 0..31: 5 misses, 27 hits: E = 27/31 as well.
  std::vector<std::string> labels(5, "A");
  labels.resize(36, "B");
  const RetrievalEvaluation e = evaluate(std::vector<double>(36 * 36, 0.0), labels);
  EXPECT_NEAR(e.per_query[0].e_measure, 2.0 / 9, 1e-12);
  EXPECT_NEAR(e.per_query[5].e_measure, 27.0 / 31, 1e-12);
  EXPECT_NEAR(e.per_query[5].first_tier, 25.0 / 30, 1e-12);
  EXPECT_NEAR(e.per_query[5].second_tier, 1.0, 1e-12);
  EXPECT_NEAR(e.per_query[35].e_measure, 27.0 / 31, 1e-12);
}

TEST(RetrievalMetrics, DcgOfASingleHitAtRankTwoIsOne) {
  // 3 models A, A, B; query 0 ranks 2 (B) first, then 1 (A): m = 1, hit at rank 2 only:
  //   DCG = G_2 / log2(2) = 1 / 1 = 1, ideal = 1 (a single relevant result) -> 1, though NN = 0:
  //   with the formula of docs/matching.md ranks 1 and 2 weigh the same.
  //   query 1 ranks 0 first: DCG 1. Query 2 (B) is skipped.
  const std::vector<double> d = {
      0, 2, 1,  //
      1, 0, 2,  //
      1, 2, 0,  //
  };
  const RetrievalEvaluation e = evaluate(d, {"A", "A", "B"});
  expect_scores(e.per_query[0], 0, 0, 1, 2.0 / 33, 1, "query 0");
  EXPECT_DOUBLE_EQ(e.per_query[0].dcg, 1.0);
}

TEST(RetrievalMetrics, ImperfectRankingsAndTheirPrecisionRecallCurve) {
  // A = {0,1,2} (n = 3, m = 2), B = {3,4} (n = 2, m = 1); rankings given row by row.
  //   q0 (A): 1,3,4,2 -> hits at ranks 1, 4: NN 1, FT (first 2) 1/2, ST (first 4) 1, E 2/17,
  //           DCG (1 + 1/log2(4)) / 2 = 1.5/2 = 0.75.
  //           PR: (R 0.5, P 1), (R 1, P 2/4) -> interpolated 1 at recall <= 0.5, 0.5 above.
  //   q1 (A): 0,2,3,4 -> hits at ranks 1, 2: NN 1, FT 1, ST 1, E 2/17, DCG 1. PR: 1 everywhere.
  //   q2 (A): 3,0,1,4 -> hits at ranks 2, 3: NN 0, FT 1/2, ST 1, E 2/17,
  //           DCG (1/log2(2) + 1/log2(3)) / 2 = 1.6309298/2 = 0.8154649.
  //           PR: (0.5, 1/2), (1, 2/3) -> interpolated max(1/2, 2/3) = 2/3 everywhere.
  //   q3 (B): 4,0,1,2 -> hit at rank 1: NN 1, FT 1, ST 1, E 2/33, DCG 1. PR: 1 everywhere.
  //   q4 (B): 0,1,3,2 -> hit at rank 3: NN 0, FT 0, ST (first 2) 0, E 2/33, DCG 1/log2(3).
  //           PR: (1, 1/3) -> 1/3 everywhere.
  //   mean: NN 3/5; FT (1/2 + 1 + 1/2 + 1 + 0)/5 = 3/5; ST 4/5; E (3 * 2/17 + 2 * 2/33)/5;
  //         DCG (0.75 + 1 + 0.8154649 + 1 + 0.6309298)/5 = 4.1963947/5 = 0.8392789.
  //   per class: A: NN 2/3, FT 2/3, ST 1, E 2/17, DCG 2.5654649/3 = 0.8551550;
  //              B: NN 1/2, FT 1/2, ST 1/2, E 2/33, DCG 1.6309298/2 = 0.8154649.
  //   PR mean: recall 0 .. 0.5 (levels 0-10): (1 + 1 + 2/3 + 1 + 1/3)/5 = 4/5;
  //            recall 0.55 .. 1 (levels 11-20): (1/2 + 1 + 2/3 + 1 + 1/3)/5 = 3.5/5 = 0.7.
  //   confusions: q2 -> 3 (A,B), q4 -> 0 (B,A): one each, by label.
  const std::vector<double> d = from_rankings({
      {1, 3, 4, 2},
      {0, 2, 3, 4},
      {3, 0, 1, 4},
      {4, 0, 1, 2},
      {0, 1, 3, 2},
  });
  const RetrievalEvaluation e = evaluate(d, {"A", "A", "A", "B", "B"});
  expect_scores(e.per_query[0], 1, 0.5, 1, 2.0 / 17, 0.75, "query 0");
  expect_scores(e.per_query[1], 1, 1, 1, 2.0 / 17, 1, "query 1");
  expect_scores(e.per_query[2], 0, 0.5, 1, 2.0 / 17, (1 + kInvLog2Of3) / 2, "query 2");
  expect_scores(e.per_query[3], 1, 1, 1, 2.0 / 33, 1, "query 3");
  expect_scores(e.per_query[4], 0, 0, 0, 2.0 / 33, kInvLog2Of3, "query 4");
  const double mean_dcg = (0.75 + 1 + (1 + kInvLog2Of3) / 2 + 1 + kInvLog2Of3) / 5;
  EXPECT_NEAR(mean_dcg, 0.8392789, 1e-7);
  expect_scores(e.mean, 0.6, 0.6, 0.8, (6.0 / 17 + 4.0 / 33) / 5, mean_dcg, "mean");
  ASSERT_EQ(e.per_class.size(), 2u);
  EXPECT_EQ(e.per_class[0].size, 3);
  EXPECT_EQ(e.per_class[1].size, 2);
  expect_scores(e.per_class[0].scores, 2.0 / 3, 2.0 / 3, 1, 2.0 / 17,
                (0.75 + 1 + (1 + kInvLog2Of3) / 2) / 3, "class A");
  EXPECT_NEAR(e.per_class[0].scores.dcg, 0.8551550, 1e-7);
  expect_scores(e.per_class[1].scores, 0.5, 0.5, 0.5, 2.0 / 33, (1 + kInvLog2Of3) / 2, "class B");
  std::vector<double> curve(21, 0.7);
  for (int k = 0; k <= 10; ++k) curve[k] = 0.8;
  expect_curve(e.precision_recall, curve);
  ASSERT_EQ(e.confusions.size(), 2u);
  EXPECT_EQ(e.confusions[0].query_label, "A");
  EXPECT_EQ(e.confusions[0].result_label, "B");
  EXPECT_EQ(e.confusions[1].query_label, "B");
  EXPECT_EQ(e.confusions[1].result_label, "A");
}

TEST(RetrievalMetrics, ConfusionsAreGroupedMostFrequentFirstThenByLabels) {
  // A = {0,1,2}, B = {3,4}, C = {5,6}. Each query's first result is chosen (distance 1, all others
  // 2, so the rest follows by index):
  //   q0 (A) -> 3 (B): wrong (A,B)      q1 (A) -> 5 (C): wrong (A,C)    q2 (A) -> 0: right
  //   q3 (B) -> 5 (C): wrong (B,C)      q4 (B) -> 6 (C): wrong (B,C)
  //   q5 (C) -> 0 (A): wrong (C,A)      q6 (C) -> 5: right
  //   -> (B,C) 2; then the count-1 groups by query label, then result label: (A,B), (A,C), (C,A).
  //   NN mean = 2/7.
  const std::vector<int> first = {3, 5, 0, 5, 6, 0, 5};
  std::vector<double> d(49, 2.0);
  for (int i = 0; i < 7; ++i) d[i * 7 + first[i]] = 1.0;
  const RetrievalEvaluation e = evaluate(d, {"A", "A", "A", "B", "B", "C", "C"});
  EXPECT_NEAR(e.mean.nearest_neighbour, 2.0 / 7, 1e-12);
  struct Expected {
    const char *query, *result;
    int count;
  };
  const std::vector<Expected> expected = {
      {"B", "C", 2}, {"A", "B", 1}, {"A", "C", 1}, {"C", "A", 1}};
  ASSERT_EQ(e.confusions.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(e.confusions[k].query_label, expected[k].query) << k;
    EXPECT_EQ(e.confusions[k].result_label, expected[k].result) << k;
    EXPECT_EQ(e.confusions[k].count, expected[k].count) << k;
  }
  ASSERT_EQ(e.per_class.size(), 3u);
  EXPECT_EQ(e.per_class[2].label, "C");
  EXPECT_NEAR(e.per_class[2].scores.nearest_neighbour, 0.5, 1e-12);
}

TEST(RetrievalMetrics, LabelsThatDoNotMatchTheMatrixAreAnError) {
  const Result<RetrievalEvaluation> r = evaluate_retrieval(std::vector<double>(9, 1.0), {"A", "B"});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "labels_mismatch");
  const Result<RetrievalEvaluation> empty = evaluate_retrieval({}, {"A"});
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().code, "labels_mismatch");
}

TEST(RetrievalMetrics, NonSquareMatrixIsAnError) {
  const Result<RetrievalEvaluation> r = evaluate_retrieval(std::vector<double>(8, 1.0), {"A", "B"});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "distances_invalid");
}

TEST(RetrievalMetrics, NaNDistanceIsAnError) {
  std::vector<double> d(9, 1.0);
  d[1 * 3 + 2] = std::numeric_limits<double>::quiet_NaN();
  const Result<RetrievalEvaluation> r = evaluate_retrieval(d, {"A", "A", "B"});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, "distances_invalid");
  EXPECT_NE(r.error().message.find("model 1 to model 2"), std::string::npos) << r.error().message;
}

TEST(RetrievalMetrics, InfiniteDistancesRankLast) {
  // Labels A, A, B. Query 0: d = -, inf, 1 -> ranking 2, 1: hit at rank 2 (NN 0).
  const double inf = std::numeric_limits<double>::infinity();
  const RetrievalEvaluation e = evaluate({0, inf, 1, 1, 0, 2, 1, 1, 0}, {"A", "A", "B"});
  EXPECT_EQ(e.per_query[0].nearest_neighbour, 0);
  EXPECT_EQ(e.per_query[1].nearest_neighbour, 1);
}

}  // namespace
}  // namespace reebdex
