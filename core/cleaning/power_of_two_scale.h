// Rescaling positions by an exact power of two. Multiplying a double by 2^k only changes its
// exponent (short of overflow or subnormals), so an analysis run on positions whose largest extent
// is brought into [0.5, 1) gives bit for bit what it would in the file's own units, while
// coordinates of 1e-300 or 1e300 no longer underflow or overflow the squares, products and float
// edge lengths computed along the way.
#pragma once

#include <span>
#include <vector>

#include "core/mesh/mesh.h"

namespace reebdex {

// The k for which 2^k × the largest side of the bounding box of the triangles' corners lies in
// [0.5, 1); 0 when there are no triangles or the box is a point.
int normalising_exponent(std::span<const Vec3> positions, std::span<const Triangle> triangles);

// Every coordinate multiplied by 2^exponent.
void scale_positions(std::span<Vec3> positions, int exponent);

// x × 2^exponent, kept finite and, unless x is 0, nonzero: the area of a mesh 1e300 across (1e600)
// is given as the largest double, that of one 1e-300 across as the smallest, never inf or 0.
double saturating_ldexp(double x, int exponent);

}  // namespace reebdex
