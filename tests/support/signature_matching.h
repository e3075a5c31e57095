// Comparing two shapes' chart sets in tests: the mean absolute difference of two signatures, and
// the best pairing of same-type charts (brute force over permutations for small sets, greedy
// beyond) so that tests can say "the same multiset within epsilon".
#pragma once

#include <vector>

#include "core/signatures/shape_signature.h"

namespace reebdex::testing {

double signature_distance(const Signature& a, const Signature& b);

struct ChartPairing {
  bool same_counts = false;       // as many disks and as many annuli on both sides
  double worst = 0;               // largest distance among paired charts
  std::vector<double> distances;  // one per pair
};

ChartPairing pair_charts(const std::vector<ReebChart>& a, const std::vector<ReebChart>& b);

}  // namespace reebdex::testing
