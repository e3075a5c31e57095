// The chart distances a model distance is made of: the mean absolute difference of two charts'
// 64 samples, for every pair of two chart lists at once (the cost matrix of an assignment).
// Highway's vectors on the machine's widest target (sample_distances_kernel.cpp); every target
// adds the same numbers in the same order as mean_absolute_difference, so that a distance is the
// same whichever the machine.
#pragma once

#include <span>

#include "core/matching/chart_set.h"

namespace reebdex {

// Sixteen partial sums, each over every sixteenth sample in order, then added in a tree (8, 4,
// 2, 1 apart), divided by 64 in double: the reference of the kernel.
double mean_absolute_difference(const ChartSamples& a, const ChartSamples& b);

// out[i * b.size() + j] = mean_absolute_difference(a[i].samples, b[j].samples).
void sample_distances(std::span<const ChartDescriptor> a, std::span<const ChartDescriptor> b,
                      std::span<double> out);

}  // namespace reebdex
