// Bit-for-bit equality of charts, chart sets (with their log spectra and rigid terms; equal floats
// compare equal, and no spectrum or rigid term holds a NaN) and whole index snapshots, for tests
// that compare what an index holds with what was written or freshly computed.
#pragma once

#include <gtest/gtest.h>

#include <cstring>

#include "core/matching/chart_set.h"
#include "storage/model_index.h"

namespace reebdex::testing {

inline bool same_chart(const ChartDescriptor& a, const ChartDescriptor& b) {
  return a.chart_id == b.chart_id && a.area_ratio == b.area_ratio &&
         a.f_span_ratio == b.f_span_ratio && a.samples == b.samples &&
         std::memcmp(a.blocks.data(), b.blocks.data(), sizeof(SignatureBlocks)) == 0 &&
         a.lower_node == b.lower_node && a.upper_node == b.upper_node;
}

inline bool same_set(const ChartSet& a, const ChartSet& b) {
  if (a.minimum_disks != b.minimum_disks || a.disks.size() != b.disks.size() ||
      a.annuli.size() != b.annuli.size() || a.log_spectrum != b.log_spectrum ||
      a.rigid != b.rigid || a.d2 != b.d2)
    return false;
  for (std::size_t i = 0; i < a.disks.size(); ++i)
    if (!same_chart(a.disks[i], b.disks[i])) return false;
  for (std::size_t i = 0; i < a.annuli.size(); ++i)
    if (!same_chart(a.annuli[i], b.annuli[i])) return false;
  return true;
}

// Same collections, ids, labels and chart sets, in the same order (however cut into pages).
inline void expect_same_snapshot(const IndexSnapshot& a, const IndexSnapshot& b) {
  ASSERT_EQ(a.collections.size(), b.collections.size());
  for (std::size_t c = 0; c < a.collections.size(); ++c) {
    const CollectionSnapshot& x = *a.collections[c];
    const CollectionSnapshot& y = *b.collections[c];
    EXPECT_EQ(x.name, y.name);
    ASSERT_EQ(x.models.size(), y.models.size());
    for (std::size_t m = 0; m < x.models.size(); ++m) {
      EXPECT_EQ(x.models.id(m), y.models.id(m));
      EXPECT_EQ(x.models.label(m), y.models.label(m));
      EXPECT_TRUE(same_set(x.models.charts(m), y.models.charts(m)))
          << x.name << "/" << x.models.id(m);
    }
  }
}

}  // namespace reebdex::testing
