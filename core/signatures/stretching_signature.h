// The stretching signature of a Reeb chart (paper §4): lambda(rho) = A(rho) / A_D(rho), the area
// of the chart's sub-level set of rho over that of the canonical disk or annulus, sampled at
// rho_k = k / 64. rho runs from the chart's origin level (its extremum, or the boundary of
// shorter perimeter of an annulus) to its other end; lengths are divided by that f-span (floored,
// see SignatureOptions::span_floor_fraction, so that vanishing charts get vanishing signatures).
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/reeb/chart_partition.h"

namespace reebdex {

constexpr int kSignatureSamples = 64;
using Signature = std::array<float, kSignatureSamples>;

enum class ChartType { disk, annulus };
const char* chart_type_name(ChartType type);

// Where rho is 0 and where it is 1, as values of f, and the canonical domain. Areas are divided by
// length_scale^2: the chart's f-span, unless a floor applies (0 means "the span").
struct ChartFrame {
  double f_origin = 0;
  double f_end = 1;
  ChartType type = ChartType::disk;
  double length_scale = 0;
};

// One signature per chart of `partition`, in one pass over its pieces.
std::vector<Signature> stretching_signatures(const TriangleMesh& mesh, std::span<const double> f,
                                             const ChartPartition& partition,
                                             std::span<const ChartFrame> frames);

// The signature of a whole (open) mesh read as one chart; for tests with known answers (a flat
// disk, a cone) where f is a distance from the centre or apex.
Signature stretching_signature(const TriangleMesh& mesh, std::span<const double> f,
                               const ChartFrame& frame);

}  // namespace reebdex
