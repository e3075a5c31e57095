// A chart cut short is a piece of a chart (docs/matching.md, Partial similarity). A disk grown
// from a feature point has lambda(rho) = A(rho S) / (pi (rho S)^2), S its f-span: the area of the
// geodesic ball around the tip over a flat disk's, read up to radius S. A piece of it that stops
// sooner, at S' (where a part was cut, or where a front from the cut meets it), has the samples of
// the whole at rho t, t = S' / S. The scales of a part and of its whole are unrelated, so t is not
// known: the distance is the least over a range of t.
#pragma once

#include <limits>

#include "core/matching/chart_set.h"

namespace reebdex {

// The ratios tried: 2^(k/4) from 1/16 to 1. A piece is never longer than its whole: the range
// 1/8 to 2 before (the piece running on past the whole's end, its samples there at a price)
// ranked TOSCA's parts worse (NN 17.7 % against 21.6 %, README, Parts).
constexpr int kPieceScales = 17;

// min over t of the mean, over the piece's 64 samples, of |piece(rho) - whole(rho t)| (whole's
// samples interpolated linearly), in the samples' own scale. Scales are given up as soon as they
// cannot beat `limit` or the best so far: a result of `limit` means none is below it.
double piece_distance(const ChartDescriptor& piece, const ChartDescriptor& whole,
                      double limit = std::numeric_limits<double>::infinity());

}  // namespace reebdex
