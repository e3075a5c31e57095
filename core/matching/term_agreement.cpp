#include "core/matching/term_agreement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/base/parallel_for.h"
#include "core/matching/model_distance.h"
#include "core/matching/rigid_distance.h"
#include "core/matching/spectral_distance.h"
#include "core/signatures/d2_distribution.h"

namespace reebdex {
namespace {

bool has_every_term(const ChartSet& set) {
  return !set.log_spectrum.empty() && !set.rigid.empty() && !set.d2.empty();
}

// d2_distance of two stored histograms; a histogram of another size is none (ranks last).
double d2_part(std::span<const float> a, std::span<const float> b) {
  if (a.size() != std::size_t(kD2Bins) || b.size() != std::size_t(kD2Bins))
    return std::numeric_limits<double>::infinity();
  return d2_distance(std::span<const float, kD2Bins>(a.data(), kD2Bins),
                     std::span<const float, kD2Bins>(b.data(), kD2Bins));
}

enum Term { charts, spectrum, panorama, d2, term_count };

// Row i of each term's distance matrix over the sample (every term is symmetric but the chart
// assignment's ties; a row each keeps the rows independent across threads).
std::vector<double> term_row(const std::vector<const ChartSet*>& sets, std::size_t i, Term term,
                             ModelMatcher& matcher) {
  std::vector<double> row(sets.size());
  for (std::size_t j = 0; j < sets.size(); ++j) {
    const ChartSet &a = *sets[i], &b = *sets[j];
    switch (term) {
      case charts:
        row[j] = matcher.distance(a, b);
        break;
      case spectrum:
        row[j] = spectral_distance(a.log_spectrum, b.log_spectrum, matcher.options().spectral_form);
        break;
      case panorama:
        row[j] = rigid_distance(a.rigid, b.rigid);
        break;
      default:
        row[j] = d2_part(a.d2, b.d2);
        break;
    }
    // A NaN would break the nearest neighbours' ordering (as in ranking): it ranks last.
    if (!std::isfinite(row[j])) row[j] = std::numeric_limits<double>::infinity();
  }
  return row;
}

// The k nearest of `row` but `self`, ties by position.
std::vector<std::size_t> nearest(const std::vector<double>& row, std::size_t self, int k) {
  std::vector<std::size_t> order(row.size());
  std::iota(order.begin(), order.end(), 0);
  order.erase(order.begin() + std::ptrdiff_t(self));
  const auto count = std::min<std::size_t>(std::size_t(k), order.size());
  std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(count), order.end(),
                    [&row](std::size_t a, std::size_t b) {
                      return row[a] < row[b] || (row[a] == row[b] && a < b);
                    });
  order.resize(count);
  std::sort(order.begin(), order.end());
  return order;
}

double shared_share(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  std::vector<std::size_t> both;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  return a.empty() ? 0.0 : double(both.size()) / double(a.size());
}

}  // namespace

std::vector<std::size_t> agreement_sample(std::size_t models) {
  const std::size_t count = std::min(models, kAgreementSample);
  std::vector<std::size_t> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = i * models / count;
  return out;
}

TermAgreement term_agreement(std::span<const ChartSet* const> sample,
                             const ModelDistanceOptions& charts_options, int threads) {
  std::vector<const ChartSet*> sets;
  for (const ChartSet* s : sample)
    if (s && has_every_term(*s)) sets.push_back(s);
  TermAgreement out;
  out.models = sets.size();
  if (sets.size() < kAgreementMinimum) return out;
  ModelDistanceOptions options = charts_options;
  options.method = RankingMethod::rcu;
  std::vector<double> intrinsic(sets.size()), extrinsic(sets.size());
  parallel_for(sets.size(), threads, [&](std::size_t i) {
    ModelMatcher matcher(options);
    std::vector<std::size_t> near[term_count];
    for (int t = 0; t < term_count; ++t)
      near[t] = nearest(term_row(sets, i, Term(t), matcher), i, kAgreementNeighbours);
    intrinsic[i] = shared_share(near[charts], near[spectrum]);
    extrinsic[i] = shared_share(near[panorama], near[d2]);
  });
  const double n = double(sets.size());
  out.intrinsic = std::accumulate(intrinsic.begin(), intrinsic.end(), 0.0) / n;
  out.extrinsic = std::accumulate(extrinsic.begin(), extrinsic.end(), 0.0) / n;
  return out;
}

double automatic_rigid_weight(const TermAgreement& agreement) {
  const double lead = agreement.models < kAgreementMinimum
                          ? 0.0
                          : (agreement.extrinsic - agreement.intrinsic) / kAgreementScale;
  return kMaxRigidWeight / (1 + std::exp(-lead));
}

}  // namespace reebdex
