#include "core/evaluation/retrieval_metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>

namespace reebdex {
namespace {

constexpr int kEMeasureResults = 32;

// Largest s with s * s <= v.
std::size_t integer_sqrt(std::size_t v) {
  std::size_t s = static_cast<std::size_t>(std::sqrt(static_cast<double>(v)));
  while (s > 0 && s * s > v) --s;
  while ((s + 1) * (s + 1) <= v) ++s;
  return s;
}

// hits[r] = whether the result at rank r + 1 is in the query's class; relevant = n_c - 1 >= 1.
RetrievalScores score_ranking(const std::vector<char>& hits, int relevant) {
  RetrievalScores s;
  const int results = static_cast<int>(hits.size());
  auto hits_in_first = [&](int k) {
    return static_cast<int>(std::count(hits.begin(), hits.begin() + std::min(k, results), 1));
  };
  s.nearest_neighbour = results > 0 && hits[0] ? 1.0 : 0.0;
  s.first_tier = double(hits_in_first(relevant)) / relevant;
  s.second_tier = double(hits_in_first(2 * relevant)) / relevant;

  // With fewer than 32 results P is still hits / 32 (docs/matching.md, Retrieval metrics).
  const int e_hits = hits_in_first(kEMeasureResults);
  if (e_hits > 0) {
    const double p = double(e_hits) / kEMeasureResults, r = double(e_hits) / relevant;
    s.e_measure = 2 * p * r / (p + r);
  }

  double dcg = 0, ideal = 1;
  for (int rank = 1; rank <= results; ++rank) {
    if (hits[rank - 1]) dcg += rank == 1 ? 1.0 : 1.0 / std::log2(double(rank));
  }
  for (int rank = 2; rank <= relevant; ++rank) ideal += 1.0 / std::log2(double(rank));
  s.dcg = dcg / ideal;
  return s;
}

// Interpolated precision at recall level/20 for level = 0..20: the largest precision at any
// recall >= the level. k/relevant and level/20 are correctly rounded quotients of integers, so
// equal fractions compare equal.
std::vector<double> interpolated_precision(const std::vector<char>& hits, int relevant) {
  std::vector<double> recall, precision;
  int found = 0;
  for (std::size_t r = 0; r < hits.size(); ++r) {
    if (!hits[r]) continue;
    ++found;
    recall.push_back(double(found) / relevant);
    precision.push_back(double(found) / double(r + 1));
  }
  // Running maximum from the end: best[k] = max precision at recall >= recall[k].
  for (std::size_t k = precision.size(); k-- > 1;) {
    precision[k - 1] = std::max(precision[k - 1], precision[k]);
  }
  std::vector<double> out(kPrecisionRecallLevels, 0.0);
  std::size_t k = 0;
  for (int level = 0; level < kPrecisionRecallLevels; ++level) {
    const double at = double(level) / (kPrecisionRecallLevels - 1);
    while (k < recall.size() && recall[k] < at) ++k;
    out[level] = k < recall.size() ? precision[k] : 0.0;
  }
  return out;
}

void accumulate(RetrievalScores& sum, const RetrievalScores& s) {
  sum.nearest_neighbour += s.nearest_neighbour;
  sum.first_tier += s.first_tier;
  sum.second_tier += s.second_tier;
  sum.e_measure += s.e_measure;
  sum.dcg += s.dcg;
}

RetrievalScores divided(RetrievalScores s, int count) {
  if (count == 0) return RetrievalScores{};
  s.nearest_neighbour /= count;
  s.first_tier /= count;
  s.second_tier /= count;
  s.e_measure /= count;
  s.dcg /= count;
  return s;
}

}  // namespace

Result<RetrievalEvaluation> evaluate_retrieval(std::span<const double> distances,
                                               const std::vector<std::string>& labels) {
  const std::size_t n = integer_sqrt(distances.size());
  if (n * n != distances.size()) {
    return make_error("distances_invalid", "the distance matrix has " +
                                               std::to_string(distances.size()) +
                                               " entries, which is not n*n for any n");
  }
  if (labels.size() != n) {
    return make_error("labels_mismatch", "the distance matrix is " + std::to_string(n) + "x" +
                                             std::to_string(n) + " but there are " +
                                             std::to_string(labels.size()) + " labels");
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i != j && std::isnan(distances[i * n + j])) {
        return make_error("distances_invalid", "distance from model " + std::to_string(i) +
                                                   " to model " + std::to_string(j) + " is NaN");
      }
    }
  }

  std::map<std::string, int> class_size;
  for (const std::string& label : labels) ++class_size[label];

  RetrievalEvaluation out;
  out.per_query.assign(n, RetrievalScores{});
  std::map<std::string, RetrievalScores> class_sum;
  std::map<std::pair<std::string, std::string>, int> confusion_count;
  std::vector<double> precision_sum(kPrecisionRecallLevels, 0.0);
  RetrievalScores sum;

  std::vector<int> ranking;
  std::vector<char> hits;
  for (std::size_t i = 0; i < n; ++i) {
    const int size = class_size[labels[i]];
    if (size < 2) {
      ++out.skipped_queries;
      out.skipped.push_back(static_cast<int>(i));
      continue;
    }
    const double* row = distances.data() + i * n;
    ranking.clear();
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i) ranking.push_back(static_cast<int>(j));
    }
    std::sort(ranking.begin(), ranking.end(),
              [row](int a, int b) { return row[a] < row[b] || (row[a] == row[b] && a < b); });
    hits.clear();
    for (int j : ranking) hits.push_back(labels[j] == labels[i] ? 1 : 0);

    const int relevant = size - 1;
    const RetrievalScores s = score_ranking(hits, relevant);
    out.per_query[i] = s;
    accumulate(sum, s);
    accumulate(class_sum[labels[i]], s);
    if (!hits[0]) ++confusion_count[{labels[i], labels[ranking[0]]}];
    const std::vector<double> p = interpolated_precision(hits, relevant);
    for (int level = 0; level < kPrecisionRecallLevels; ++level) precision_sum[level] += p[level];
    ++out.queries;
  }

  out.mean = divided(sum, out.queries);
  for (const auto& [label, class_total] : class_sum) {  // std::map: sorted by label
    const int size = class_size[label];
    out.per_class.push_back({label, size, divided(class_total, size)});
  }
  for (const auto& [labels_pair, count] : confusion_count) {
    out.confusions.push_back({labels_pair.first, labels_pair.second, count});
  }
  std::stable_sort(out.confusions.begin(), out.confusions.end(),  // map order settles ties
                   [](const Confusion& a, const Confusion& b) { return a.count > b.count; });
  for (int level = 0; level < kPrecisionRecallLevels; ++level) {
    out.precision_recall.push_back({double(level) / (kPrecisionRecallLevels - 1),
                                    out.queries > 0 ? precision_sum[level] / out.queries : 0.0});
  }
  return out;
}

}  // namespace reebdex
