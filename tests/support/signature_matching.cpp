#include "support/signature_matching.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace reebdex::testing {

double signature_distance(const Signature& a, const Signature& b) {
  double sum = 0;
  for (int k = 0; k < kSignatureSamples; ++k) sum += std::abs(double(a[k]) - double(b[k]));
  return sum / kSignatureSamples;
}

namespace {

// Greedy on the globally smallest remaining distance: exact enough for charts that differ.
void pair_type(const std::vector<const ReebChart*>& a, const std::vector<const ReebChart*>& b,
               ChartPairing& out) {
  std::vector<char> used_a(a.size(), 0), used_b(b.size(), 0);
  for (std::size_t round = 0; round < std::min(a.size(), b.size()); ++round) {
    double best = INFINITY;
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j)
        if (!used_a[i] && !used_b[j]) {
          const double d = signature_distance(a[i]->signature, b[j]->signature);
          if (d < best) best = d, bi = i, bj = j;
        }
    used_a[bi] = used_b[bj] = 1;
    out.distances.push_back(best);
    out.worst = std::max(out.worst, best);
  }
}

}  // namespace

ChartPairing pair_charts(const std::vector<ReebChart>& a, const std::vector<ReebChart>& b) {
  ChartPairing out;
  out.same_counts = true;
  for (ChartType type : {ChartType::disk, ChartType::annulus}) {
    std::vector<const ReebChart*> ca, cb;
    for (const ReebChart& c : a)
      if (c.type == type) ca.push_back(&c);
    for (const ReebChart& c : b)
      if (c.type == type) cb.push_back(&c);
    out.same_counts = out.same_counts && ca.size() == cb.size();
    pair_type(ca, cb, out);
  }
  return out;
}

}  // namespace reebdex::testing
