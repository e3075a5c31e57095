// Pose (paper §4, fig. 4b): a limb's Reeb chart, bounded by the level curve where the limb joins
// the body, keeps nearly the same stretching signature when the limb bends at the elbow, and is
// much closer to its straight self than to the chart of a limb of another shape (a tapered one).
// The limbs are on a body (shapes::body_with_bent_limb) rather than free: on a free capsule the
// tip charts end where the fronts from the two tips meet, which moves with the bend for reasons
// that have nothing to do with the limb.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/signatures/shape_signature.h"
#include "support/shapes.h"
#include "support/signature_matching.h"

namespace reebdex {
namespace {

using shapes::LimbProfile;

constexpr int kResolution = 16;  // about 11k vertices: limb rings of ~35 vertices, tapered tip ~15

struct Model {
  std::string name;
  TriangleMesh mesh;
  ShapeSignature signature;
};

Model make_model(double bend_degrees, LimbProfile profile) {
  Model m;
  m.name = std::string(profile == LimbProfile::cylinder ? "cylinder" : "tapered") + " bent " +
           std::to_string(static_cast<int>(bend_degrees));
  m.mesh = shapes::body_with_bent_limb(bend_degrees, profile, kResolution);
  auto s = compute_shape_signature(m.mesh, 0);
  if (!s.ok()) throw std::runtime_error(m.name + ": compute_shape_signature failed");
  m.signature = std::move(*s);
  return m;
}

// The four models, computed once for all tests of this file.
struct Models {
  Model cylinder_straight = make_model(0, LimbProfile::cylinder);
  Model cylinder_bent = make_model(90, LimbProfile::cylinder);
  Model tapered_straight = make_model(0, LimbProfile::tapered);
  Model tapered_bent = make_model(90, LimbProfile::tapered);
};

const Models& models() {
  static const Models m;
  return m;
}

// The feature point nearest `tip`; it must be on that tip (a limb's tip is always one).
int feature_point_at(const Model& m, Vec3 tip) {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int v : m.signature.feature_points.vertices) {
    const double d = norm(m.mesh.positions[v] - tip);
    if (d < best_distance) best = v, best_distance = d;
  }
  EXPECT_LT(best_distance, 0.3) << m.name << ": no feature point at the limb tip";
  return best;
}

// The disk chart whose extremum (its minimum of f, as feature points are the minima) is the
// feature point at `tip`: the chart of that limb, from its tip to where it joins the body.
const ReebChart& limb_chart(const Model& m, Vec3 tip) {
  const int vertex = feature_point_at(m, tip);
  const auto& nodes = m.signature.reeb_graph.nodes;
  for (const ReebChart& c : m.signature.charts) {
    if (c.type != ChartType::disk) continue;
    for (int node : {c.lower_node, c.upper_node})
      if (nodes[node].kind == CriticalKind::minimum && nodes[node].vertex == vertex) return c;
  }
  throw std::runtime_error(m.name + ": no disk chart at the limb tip");
}

const ReebChart& test_limb_chart(const Model& m, double bend_degrees) {
  return limb_chart(m, shapes::bent_limb_tip(bend_degrees));
}

double distance(const ReebChart& a, const ReebChart& b) {
  return testing::signature_distance(a.signature, b.signature);
}

void print_chart(const char* name, const ReebChart& c) {
  std::printf(
      "  %-18s area ratio %.3f, f-span ratio %.3f, lambda at rho = 1/64, 1/4, 1/2, 3/4, 1:"
      " %.3f %.3f %.3f %.3f %.3f\n",
      name, c.area_ratio, c.f_span_ratio, c.signature[0], c.signature[15], c.signature[31],
      c.signature[47], c.signature[63]);
}

TEST(PoseInsensitivity, BentLimbChartIsCloserToStraightThanATaperedLimbIs) {
  const Models& m = models();
  const ReebChart& cyl0 = test_limb_chart(m.cylinder_straight, 0);
  const ReebChart& cyl90 = test_limb_chart(m.cylinder_bent, 90);
  const ReebChart& tap0 = test_limb_chart(m.tapered_straight, 0);
  const ReebChart& tap90 = test_limb_chart(m.tapered_bent, 90);
  std::printf("test limb charts:\n");
  print_chart("cylinder straight", cyl0);
  print_chart("cylinder bent 90", cyl90);
  print_chart("tapered straight", tap0);
  print_chart("tapered bent 90", tap90);

  const double bend_cylinder = distance(cyl0, cyl90), bend_tapered = distance(tap0, tap90);
  // The other shape in any pose: bending the tapered limb raises its lambda towards the
  // cylinder's, so the closest cross pair is not the straight-straight one.
  const double other_shape = std::min(
      {distance(cyl0, tap0), distance(cyl0, tap90), distance(cyl90, tap0), distance(cyl90, tap90)});
  std::printf(
      "bending: cylinder %.4f, tapered %.4f; cylinder vs tapered: straight %.4f, "
      "straight-bent %.4f, bent-straight %.4f, bent %.4f\n",
      bend_cylinder, bend_tapered, distance(cyl0, tap0), distance(cyl0, tap90),
      distance(cyl90, tap0), distance(cyl90, tap90));
  std::printf("margins: cylinder %.1f, tapered %.1f\n", other_shape / bend_cylinder,
              other_shape / bend_tapered);
  // Measured at resolution 16: bending moves the cylinder's chart by 0.030 and the tapered one's
  // by 0.019, the closest cylinder/tapered pair is 0.104 apart: margins 3.5 and 5.5 (3.9 / 3.0
  // at resolution 20, 4.1 / 2.6 at 12). The margin is modest for a reason in the method, not in
  // the test: the front from the tip cuts across the inside of the elbow, so the chart's f-span
  // shrinks by 4 % and its area grows by 6 %; as rho = f / span, lambda rises by 0.02 to 0.04
  // from rho = 0.2 on (before the elbow itself), and more past it. The tapered profile (same mean
  // radius, so the same lateral area) differs from the cylinder mostly near the tip, and its
  // lambda meets the cylinder's at rho = 1.
  constexpr double kMargin = 2;
  EXPECT_LT(kMargin * bend_cylinder, other_shape);
  EXPECT_LT(kMargin * bend_tapered, other_shape);
}

// Bending the test limb changes f only near it: the reference limbs' charts end where their own
// fronts meet, on the far side of the body, and the voxel grid is the same for every bend.
TEST(PoseInsensitivity, BendingOneLimbLeavesTheOtherLimbsChartsAlone) {
  const Models& m = models();
  // Measured: 0 at resolution 16 (the same surface and feature points there); up to 0.007 at
  // resolution 20, where the bend moves a reference tip's feature point by a vertex. A third of
  // what the bend does to the test limb's own chart.
  constexpr double kUnchanged = 0.01;
  for (const auto& [straight, bent] : {std::pair{&m.cylinder_straight, &m.cylinder_bent},
                                       std::pair{&m.tapered_straight, &m.tapered_bent}}) {
    for (Vec3 tip : shapes::reference_limb_tips()) {
      const double d = distance(limb_chart(*straight, tip), limb_chart(*bent, tip));
      std::printf("%s vs %s, reference limb at (%.2f, %.2f): %.2e\n", straight->name.c_str(),
                  bent->name.c_str(), tip.x, tip.y, d);
      EXPECT_LT(d, kUnchanged);
    }
  }
}

}  // namespace
}  // namespace reebdex
