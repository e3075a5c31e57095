// Exact area of the part of a triangle where a linear function is below a value: the sub-level
// sets that the stretching signature measures, without counting whole triangles.
#pragma once

namespace reebdex {

// Triangle of area `area` whose vertex values are a <= b <= c; area where the function is <= t.
inline double area_below(double a, double b, double c, double area, double t) {
  if (t <= a) return 0;
  if (t >= c) return area;
  if (t <= b) return b > a ? area * (t - a) * (t - a) / ((b - a) * (c - a)) : 0;
  return c > b ? area * (1 - (c - t) * (c - t) / ((c - a) * (c - b))) : area;
}

}  // namespace reebdex
