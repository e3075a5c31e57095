// A hole that cleaning filled (core/cleaning/hole_filling.cpp): the centre vertex of its fan and
// the radius of its rim (perimeter / 2 pi). A partial search's query is open where it was cut, and
// its caps are not surface: the analysis reads them to leave the cut out (docs/matching.md,
// Partial similarity).
#pragma once

namespace reebdex {

struct HoleCap {
  int centre = -1;
  double radius = 0;
};

}  // namespace reebdex
