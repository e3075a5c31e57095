// One colour per chart id, the same in every drawing (PLY, SVG, the signature plots).
#pragma once

#include <array>
#include <string>

namespace reebdex {

// Distinct colours for chart ids (golden-ratio hues), as 0..255 RGB.
std::array<int, 3> chart_colour(int chart);

// "#rrggbb" of an RGB colour scaled by `shade` (0..1).
std::string hex_colour(std::array<int, 3> rgb, double shade = 1);

}  // namespace reebdex
