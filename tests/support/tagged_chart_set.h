// ChartSets of one chart: recognisable by its id, for tests of where sets go (snapshot edits,
// pages) rather than of what they hold, or by its samples, for tests of the other terms.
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

// One disk covering the whole surface whose samples all hold `value`: two such sets are as far
// apart under the charts as their values.
inline ChartSet constant_disk(float value) {
  ChartSet s;
  ChartDescriptor disk;
  disk.area_ratio = 1;
  Signature values;
  values.fill(value);
  disk.samples = ChartSamples(values);
  s.disks.push_back(disk);
  s.minimum_disks = 1;
  return s;
}

}  // namespace reebdex::testing
