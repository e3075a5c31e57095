// The stretching signatures λ(ρ) of chosen Reeb charts as one SVG line plot (paper §4's
// figures), each chart in its colour of the segmentation drawings.
#pragma once

#include <string>
#include <vector>

#include "core/signatures/shape_signature.h"

namespace reebdex {

// The charts whose ids are in `chart_ids` (all of them when it is empty), λ against ρ = k/64;
// the y axis runs from 0 to a round number above the largest λ shown.
std::string signature_curves_svg(const ShapeSignature& signature, const std::vector<int>& chart_ids,
                                 const std::string& title);

}  // namespace reebdex
