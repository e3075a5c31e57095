// The block bound's pair costs (distance_bound.h): the mean of |a - b| over two charts' 8 block
// means, for every pair of two chart lists at once. Highway's vectors run across the second list's
// charts (block_distances_kernel.cpp); every target adds in the order of the scalar reference, so
// a bound is the same whichever the machine.
#pragma once

#include <span>

#include "core/matching/chart_set.h"

namespace reebdex {

// The 8 differences added in a tree (4, 2, 1 apart) in float, divided by 8 in double: the
// reference of the kernel.
double block_distance(const SignatureBlocks& a, const SignatureBlocks& b);

// out[i * b.size() + j] = block_distance(a[i].blocks, b[j].blocks).
void block_distances(std::span<const ChartDescriptor> a, std::span<const ChartDescriptor> b,
                     std::span<double> out);

}  // namespace reebdex
