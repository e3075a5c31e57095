// From a shape's Reeb charts to chart rows and back: chart_set_from_stored(stored_charts(s))
// is chart_set(s) bit for bit (same groups, same order inside each group, same floats), for a
// hand-made shape that interleaves disks at minima, disks at maxima and annuli, and for real
// analyses of a shape with limbs (disks) and a torus-like surface (annuli); perimeters and
// face counts are kept.
#include <gtest/gtest.h>

#include <cstring>

#include "core/mesh/mesh_writing.h"
#include "core/pipeline/mesh_analysis.h"
#include "storage/stored_chart.h"
#include "support/shapes.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

using testing::same_chart;

void expect_same_set(const ChartSet& a, const ChartSet& b) {
  EXPECT_EQ(a.minimum_disks, b.minimum_disks);
  ASSERT_EQ(a.disks.size(), b.disks.size());
  ASSERT_EQ(a.annuli.size(), b.annuli.size());
  for (std::size_t i = 0; i < a.disks.size(); ++i)
    EXPECT_TRUE(same_chart(a.disks[i], b.disks[i])) << "disk " << i;
  for (std::size_t i = 0; i < a.annuli.size(); ++i)
    EXPECT_TRUE(same_chart(a.annuli[i], b.annuli[i])) << "annulus " << i;
}

ReebChart chart(int id, ChartType type, int lower, int upper, double area) {
  ReebChart c;
  c.id = id;
  c.type = type;
  c.lower_node = lower;
  c.upper_node = upper;
  c.area_ratio = area;
  c.f_span_ratio = area * 3.1;  // not representable as float: narrowing must match
  c.boundary_perimeters =
      type == ChartType::disk ? std::vector<double>{1.5} : std::vector<double>{0.75, 2.25};
  c.face_count = 100 + id;
  for (int k = 0; k < kSignatureSamples; ++k) c.signature[k] = float(id) + 0.01f * float(k);
  c.signature[0] = 0.0f;  // below the log floor
  return c;
}

ShapeSignature interleaved_shape() {
  ShapeSignature s;
  s.reeb_graph.nodes = {{0, 0.0, CriticalKind::minimum},
                        {1, 1.0, CriticalKind::maximum},
                        {2, 0.5, CriticalKind::saddle},
                        {3, 0.6, CriticalKind::saddle},
                        {4, 0.1, CriticalKind::minimum}};
  s.charts = {chart(0, ChartType::disk, 2, 1, 0.1),     chart(1, ChartType::annulus, 2, 3, 0.2),
              chart(2, ChartType::disk, 0, 2, 0.3),     chart(3, ChartType::disk, 3, 1, 0.15),
              chart(4, ChartType::annulus, 2, 3, 0.05), chart(5, ChartType::disk, 4, 3, 0.2)};
  return s;
}

TEST(StoredChart, InterleavedChartsComeBackInChartSetOrder) {
  const ShapeSignature shape = interleaved_shape();
  const std::vector<StoredChart> stored = stored_charts(shape);
  ASSERT_EQ(stored.size(), 6u);
  EXPECT_TRUE(stored[2].at_minimum);
  EXPECT_TRUE(stored[5].at_minimum);
  EXPECT_FALSE(stored[0].at_minimum);
  EXPECT_FALSE(stored[1].at_minimum);
  const ChartSet set = chart_set_from_stored(stored);
  expect_same_set(set, chart_set(shape));
  ASSERT_EQ(set.disks.size(), 4u);
  EXPECT_EQ(set.disks[0].chart_id, 2);  // minima first, in chart order
  EXPECT_EQ(set.disks[1].chart_id, 5);
  EXPECT_EQ(set.disks[2].chart_id, 0);
  EXPECT_EQ(set.annuli[1].chart_id, 4);
}

TEST(StoredChart, KeepsPerimetersAndFaceCounts) {
  const std::vector<StoredChart> stored = stored_charts(interleaved_shape());
  EXPECT_EQ(stored[0].perimeter_short, 1.5);
  EXPECT_FALSE(stored[0].perimeter_long);
  EXPECT_EQ(stored[1].perimeter_short, 0.75);
  EXPECT_EQ(stored[1].perimeter_long, 2.25);
  EXPECT_EQ(stored[3].face_count, 103);
  EXPECT_EQ(stored[4].chart_index, 4);
}

TEST(StoredChart, RealAnalysesComeBackBitForBit) {
  for (const TriangleMesh& mesh : {shapes::body_with_limbs(4, 12), shapes::genus_surface(2, 8)}) {
    Result<MeshAnalysis> analysis = analyse_mesh_bytes(off_text(mesh), MeshFormat::off);
    ASSERT_TRUE(analysis) << analysis.error().message;
    const ChartSet expected = chart_set(analysis->signature);
    expect_same_set(chart_set_from_stored(stored_charts(analysis->signature)), expected);
    for (SampleScale scale : {SampleScale::log, SampleScale::linear})  // the metric's scale
      expect_same_set(chart_set_from_stored(stored_charts(analysis->signature), {}, scale),
                      chart_set(analysis->signature, scale));
    EXPECT_GT(expected.minimum_disks, 0u);
    EXPECT_GT(expected.disks.size(), expected.minimum_disks);  // disks at maxima too
    // The genus-2 surface's Reeb graph has loops, hence annuli.
    if (analysis->signature.genus > 0) {
      EXPECT_FALSE(expected.annuli.empty());
    }
  }
}

}  // namespace
}  // namespace reebdex
