// Critical points of a piecewise-linear function on a closed triangle surface, from the link of
// each vertex. Every decision is taken on one total order, (f, vertex index), made explicit by
// strictly_ordered() so that plain comparisons of values agree with it everywhere downstream.
#pragma once

#include <span>
#include <vector>

#include "core/mesh/mesh_connectivity.h"

namespace reebdex {

enum class CriticalKind { minimum, maximum, saddle };

const char* critical_kind_name(CriticalKind kind);

struct CriticalPoint {
  int vertex = -1;
  CriticalKind kind = CriticalKind::saddle;
  int multiplicity = 1;  // a saddle whose link has k+1 lower runs has multiplicity k
};

// Returns values with the same order as (f, index) but no two equal: ties are separated by the
// smallest step that keeps the order, so geometry is unchanged to ~1e-12 of the range.
std::vector<double> strictly_ordered(std::span<const double> f);

// Minima, maxima and saddles of f (f must be strictly ordered), in increasing order of f.
std::vector<CriticalPoint> critical_points(const MeshConnectivity& connectivity,
                                           std::span<const double> f);

}  // namespace reebdex
