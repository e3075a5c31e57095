// A ChartSet recognisable by its one chart's id, for tests of where sets go (snapshot edits,
// pages) rather than of what they hold.
#pragma once

#include "core/matching/chart_set.h"

namespace reebdex::testing {

inline ChartSet tagged(int tag) {
  ChartSet s;
  s.disks.push_back({});
  s.disks[0].chart_id = tag;
  s.minimum_disks = 1;
  return s;
}

}  // namespace reebdex::testing
