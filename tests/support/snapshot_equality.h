// Bit-for-bit equality of charts, chart sets (with their log spectra; equal floats compare equal,
// and no spectrum holds a NaN) and whole index snapshots, for tests that compare
// what an index holds with what was written or freshly computed.
#pragma once

#include <gtest/gtest.h>

#include <cstring>

#include "core/matching/chart_set.h"
#include "storage/model_index.h"

namespace reebdex::testing {

inline bool same_chart(const ChartDescriptor& a, const ChartDescriptor& b) {
  return a.chart_id == b.chart_id && a.area_ratio == b.area_ratio &&
         a.f_span_ratio == b.f_span_ratio &&
         std::memcmp(a.signature.data(), b.signature.data(), sizeof(Signature)) == 0 &&
         std::memcmp(a.log_signature.data(), b.log_signature.data(), sizeof(Signature)) == 0;
}

inline bool same_set(const ChartSet& a, const ChartSet& b) {
  if (a.minimum_disks != b.minimum_disks || a.disks.size() != b.disks.size() ||
      a.annuli.size() != b.annuli.size() || a.log_spectrum != b.log_spectrum)
    return false;
  for (std::size_t i = 0; i < a.disks.size(); ++i)
    if (!same_chart(a.disks[i], b.disks[i])) return false;
  for (std::size_t i = 0; i < a.annuli.size(); ++i)
    if (!same_chart(a.annuli[i], b.annuli[i])) return false;
  return true;
}

// Same collections, ids, labels and chart sets, in the same order.
inline void expect_same_snapshot(const IndexSnapshot& a, const IndexSnapshot& b) {
  ASSERT_EQ(a.collections.size(), b.collections.size());
  for (std::size_t c = 0; c < a.collections.size(); ++c) {
    const CollectionSnapshot& x = *a.collections[c];
    const CollectionSnapshot& y = *b.collections[c];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.ids, y.ids);
    EXPECT_EQ(x.labels, y.labels);
    ASSERT_EQ(x.charts.size(), y.charts.size());
    for (std::size_t m = 0; m < x.charts.size(); ++m)
      EXPECT_TRUE(same_set(x.charts[m], y.charts[m])) << x.name << "/" << x.ids[m];
  }
}

}  // namespace reebdex::testing
