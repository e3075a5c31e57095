// Analyses are cut short (issue 10): a stop hook that turns true, or a time limit, makes the
// analysis return "analysis_cancelled" or "analysis_timeout" soon after, from wherever it is, and
// with no deadline nothing changes.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/base/analysis_deadline.h"
#include "core/geodesics/fast_marching.h"
#include "core/pipeline/mesh_analysis.h"
#include "support/shapes.h"

namespace {

using namespace reebdex;
using Clock = std::chrono::steady_clock;

PolygonSoup soup_of(const TriangleMesh& mesh) {
  PolygonSoup soup;
  soup.positions = mesh.positions;
  for (const Triangle& t : mesh.triangles) soup.faces.push_back({t[0], t[1], t[2]});
  return soup;
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// 163,842 vertices: about a second of analysis on the project's machine.
const PolygonSoup& large_soup() {
  static const PolygonSoup soup = soup_of(shapes::icosphere(7));
  return soup;
}

TEST(AnalysisDeadline, AHookTurningTrueCancelsALargeAnalysisWithinASecond) {
  const auto start = Clock::now();
  std::atomic<bool> gone{false};
  std::thread client([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    gone = true;
  });
  AnalysisOptions options;
  options.deadline = AnalysisDeadline::after(0, [&] { return gone.load(); });
  const Result<MeshAnalysis> analysis = analyse_polygon_soup(large_soup(), options);
  const double seconds = seconds_since(start);
  client.join();
  ASSERT_FALSE(analysis) << "the analysis finished within 150 ms: the mesh is too small";
  EXPECT_EQ(analysis.error().code, "analysis_cancelled");
  EXPECT_LT(seconds, 0.15 + 1.0) << "the analysis went on after its client had gone";
}

// The daemon's hook asks the connection of the thread it is called on, so it answers on the
// request's thread only: the spectrum, on a thread of its own, must stop with it all the same (it
// ran to its end, the simplification of the whole mesh for it included). The client leaves once
// the spectrum is under way: when the hook is first asked on another thread, or when the mesh is
// simplified for the spectrum (which the old code asked no hook in).
TEST(AnalysisDeadline, AHookThatAnswersOnItsOwnThreadOnlyStopsTheSpectrumBesideToo) {
  const std::thread::id request_thread = std::this_thread::get_id();
  std::atomic<bool> gone{false};
  std::atomic<int> beside_calls{0};
  std::atomic<Clock::rep> left_at{0};
  AnalysisOptions options;
  options.simplify_above = 1'000'000'000;  // analysed whole: the spectrum simplifies it
  options.deadline = AnalysisDeadline::after(0, [&] {
    if (std::this_thread::get_id() == request_thread) return gone.load();
    if (beside_calls++ == 0) {
      left_at = Clock::now().time_since_epoch().count();
      gone = true;
    }
    return false;
  });
  ASSERT_TRUE(options.spectrum_beside_signature);
  std::thread client([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    if (!gone.exchange(true)) left_at = Clock::now().time_since_epoch().count();
  });
  const Result<MeshAnalysis> analysis = analyse_polygon_soup(large_soup(), options);
  const auto ended = Clock::now();
  client.join();
  const double seconds =
      std::chrono::duration<double>(ended - Clock::time_point(Clock::duration(left_at.load())))
          .count();
  ASSERT_FALSE(analysis) << "the analysis finished before its client left: the mesh is too small";
  EXPECT_EQ(analysis.error().code, "analysis_cancelled");
  EXPECT_EQ(beside_calls, 0) << "the hook was asked on another thread";
  // Alone 0.05-0.1 s; under a loaded ctest -j2 up to 0.3 s.
  EXPECT_LT(seconds, 1.0) << "the spectrum went on after the client had gone";
}

TEST(AnalysisDeadline, ATimeLimitStopsALargeAnalysisWithItsError) {
  const auto start = Clock::now();
  AnalysisOptions options;
  options.deadline = AnalysisDeadline::after(0.2);
  const Result<MeshAnalysis> analysis = analyse_polygon_soup(large_soup(), options);
  const double seconds = seconds_since(start);
  ASSERT_FALSE(analysis);
  EXPECT_EQ(analysis.error().code, "analysis_timeout");
  EXPECT_NE(analysis.error().message.find("0.2 s"), std::string::npos) << analysis.error().message;
  EXPECT_LT(seconds, 0.2 + 1.0);
}

// Wherever the stop comes (the n-th check of the hook: each of the first 32, then about 100 more
// spread evenly over every check an analysis makes), the analysis returns the cancellation: no
// stage goes on with a cut-short result. The spectrum on this thread: beside, how often the
// waiting thread checks depends on which thread finishes first, and the count would not repeat.
TEST(AnalysisDeadline, AStopAtAnyCheckReturnsTheCancellation) {
  const PolygonSoup soup = soup_of(shapes::body_with_limbs(4, 12));
  int checks = 0;
  AnalysisOptions counting;
  counting.spectrum_beside_signature = false;
  counting.deadline = AnalysisDeadline::after(0, [&] { return ++checks < 0; });
  ASSERT_TRUE(analyse_polygon_soup(soup, counting));
  ASSERT_GE(checks, 5) << "too few checks to stop at";
  const int stride = std::max(1, checks / 100);
  for (int n = 1; n <= checks; n += n < 32 ? 1 : stride) {
    int calls = 0;
    AnalysisOptions options;
    options.spectrum_beside_signature = false;
    options.deadline = AnalysisDeadline::after(0, [&] { return ++calls >= n; });
    const Result<MeshAnalysis> analysis = analyse_polygon_soup(soup, options);
    ASSERT_FALSE(analysis) << "the hook said stop at check " << n << " of " << checks
                           << ", and the analysis went on";
    EXPECT_EQ(analysis.error().code, "analysis_cancelled") << "stopped at check " << n;
  }
}

TEST(AnalysisDeadline, WithoutALimitOrHookNothingChanges) {
  const PolygonSoup soup = soup_of(shapes::body_with_limbs(3, 12));
  AnalysisOptions hooked;
  hooked.deadline = AnalysisDeadline::after(3600, [] { return false; });
  const auto a = analyse_polygon_soup(soup), b = analyse_polygon_soup(soup, hooked);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->signature.f, b->signature.f);
  ASSERT_EQ(a->signature.charts.size(), b->signature.charts.size());
  for (std::size_t c = 0; c < a->signature.charts.size(); ++c)
    EXPECT_EQ(a->signature.charts[c].signature, b->signature.charts[c].signature);
  EXPECT_FALSE(AnalysisDeadline().passed());
  EXPECT_FALSE(AnalysisDeadline().reached());
}

TEST(AnalysisDeadline, AReachedDeadlineLeavesTheSolverEmptyAndARunUnfinished) {
  const TriangleMesh sphere = shapes::icosphere(5);
  const AnalysisDeadline stop = AnalysisDeadline::after(0, [] { return true; });
  EXPECT_EQ(FastMarchingSolver(sphere, stop).vertex_count(), 0);
  const FastMarchingSolver solver(sphere);
  const int source = 0;
  const std::vector<double> d = solver.distances(std::span<const int>(&source, 1),
                                                 std::numeric_limits<double>::infinity(), stop);
  int unreached = 0;
  for (double x : d) unreached += std::isinf(x);
  EXPECT_GT(unreached, sphere.vertex_count() / 2);
}

}  // namespace
