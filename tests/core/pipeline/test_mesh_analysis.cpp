// From bytes to charts through the shared entry point: format sniffing, coarse meshes refined
// before analysis, and errors passed through with their codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <string>

#include "core/mesh/mesh_writing.h"
#include "core/pipeline/mesh_analysis.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

// The corner of a cube cut off: three right angles at the origin, so each of the four corners is
// an extremity (on a regular tetrahedron the farthest points are face centres instead).
TriangleMesh tetrahedron() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
          {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

TEST(MeshAnalysis, TetrahedronIsRefinedAndGetsAFeaturePointPerCorner) {
  auto a = analyse_mesh_bytes(off_text(tetrahedron()), MeshFormat::off);
  ASSERT_TRUE(a.ok()) << a.error().code << ": " << a.error().message;
  ASSERT_FALSE(a->clean.repairs.empty());
  EXPECT_EQ(a->clean.repairs.back().kind, "subdivided_coarse_mesh");
  EXPECT_GE(a->clean.mesh.vertex_count(), 500);
  EXPECT_EQ(a->signature.feature_points.vertices.size(), 4u);
  for (const ReebChart& c : a->signature.charts)
    EXPECT_EQ(c.euler_characteristic, c.type == ChartType::disk ? 1 : 0);
}

TEST(MeshAnalysis, WithoutRefinementATetrahedronIsTooCoarse) {
  AnalysisOptions options;
  options.min_vertices = 0;
  auto a = analyse_mesh_bytes(off_text(tetrahedron()), MeshFormat::off, options);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, "mesh_too_coarse");
}

TEST(MeshAnalysis, FineMeshesAreNotRefined) {
  auto a = analyse_mesh_bytes(off_text(shapes::icosphere(3)), MeshFormat::off);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->clean.mesh.vertex_count(), 642);
  EXPECT_TRUE(a->clean.repairs.empty());
}

// The spectrum computed beside the signature, on its own thread, is the one computed after it,
// bit for bit, and the analysis's total is then its wall time (not the sum of the two).
TEST(MeshAnalysis, SpectrumBesideTheSignatureIsTheSameAsAfterIt) {
  const std::string bytes = off_text(shapes::body_with_limbs(4, 8));
  AnalysisOptions after;
  after.spectrum_beside_signature = false;
  auto one = analyse_mesh_bytes(bytes, MeshFormat::off, after);
  auto two = analyse_mesh_bytes(bytes, MeshFormat::off);
  ASSERT_TRUE(one.ok() && two.ok());
  EXPECT_FALSE(one->spectrum_in_parallel);
  EXPECT_TRUE(two->spectrum_in_parallel);
  ASSERT_EQ(two->spectrum.size(), 20u);
  EXPECT_EQ(one->spectrum, two->spectrum);
  // Side by side, the total is less than the sum of the parts and at least the longer of the two.
  const double before = two->read_ms + two->simplify_ms + two->clean_ms;
  const double signature_ms = two->signature.timings_ms.total();
  ASSERT_GT(signature_ms, 0);
  ASSERT_GT(two->spectrum_ms, 0);
  EXPECT_LT(two->total_ms(), before + signature_ms + two->spectrum_ms);
  EXPECT_GE(two->total_ms(), before + std::max(signature_ms, two->spectrum_ms));
}

// A collection made before the spectrum asks for none: none is computed.
TEST(MeshAnalysis, NoEigenvaluesNoSpectrum) {
  AnalysisOptions options;
  options.spectrum.eigenvalues = 0;
  auto a = analyse_mesh_bytes(off_text(shapes::icosphere(3)), MeshFormat::off, options);
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(a->spectrum.empty());
}

// A client gone while the signature and the spectrum are computed side by side (the hook then
// called from both threads) stops the analysis with the deadline's error, the thread joined.
TEST(MeshAnalysis, CancelledWhileBothThreadsRunReturnsTheDeadlinesError) {
  const std::string bytes = off_text(shapes::body_with_limbs(4, 8));
  std::atomic<int> checks = 0;  // how often a whole analysis checks
  AnalysisOptions counted;
  counted.deadline = AnalysisDeadline::after(0, [&] { return ++checks < 0; });
  ASSERT_TRUE(analyse_mesh_bytes(bytes, MeshFormat::off, counted).ok());
  ASSERT_GT(checks.load(), 8);
  for (int allowed : {checks / 4, checks / 2, checks * 3 / 4, checks - 2}) {
    std::atomic<int> calls = 0;
    AnalysisOptions options;
    options.deadline = AnalysisDeadline::after(0, [&] { return ++calls > allowed; });
    auto a = analyse_mesh_bytes(bytes, MeshFormat::off, options);
    ASSERT_FALSE(a.ok()) << allowed;
    EXPECT_EQ(a.error().code, "analysis_cancelled") << allowed;
  }
}

TEST(MeshAnalysis, UnknownFormatIsSniffedFromTheContent) {
  auto a = analyse_mesh_bytes(off_text(shapes::icosphere(3)), MeshFormat::unknown);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a->clean.mesh.vertex_count(), 642);
}

TEST(MeshAnalysis, ReaderErrorsKeepTheirCode) {
  auto a = analyse_mesh_bytes("OFF\n3 1 0\n0 0 0\n1 0 0\n", MeshFormat::off);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().code, "mesh_truncated");
}

}  // namespace
}  // namespace reebdex
