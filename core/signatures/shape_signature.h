// The analysis of a clean closed mesh (docs/pipeline.md, The whole analysis): geodesics, feature
// points, the Morse function, critical points, the Reeb graph simplified by persistence, Reeb
// charts with exact level-curve boundaries, and one stretching signature per chart.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "core/base/analysis_deadline.h"
#include "core/base/result.h"
#include "core/geodesics/feature_points.h"
#include "core/mesh/hole_cap.h"
#include "core/mesh/mesh.h"
#include "core/reeb/chart_partition.h"
#include "core/reeb/reeb_graph.h"
#include "core/signatures/stretching_signature.h"

namespace reebdex {

// Version of the algorithm that produced a signature; stored with every indexed model so that a
// change of method is detected and the index rebuilt. 2: degeneracy judged per face and far
// outlier vertices removed (cleaning can keep more of a mesh than version 1 did; ordinary meshes
// give the same charts bit for bit).
constexpr int kSignatureVersion = 2;

struct SignatureOptions {
  FeaturePointOptions feature_points;
  // Branches of the Reeb graph whose f-span is below this fraction of max f are cancelled.
  double persistence_fraction = 0.07;  // chosen by chart-count stability on TOSCA, see README
  // Chart lengths are normalised by the chart's f-span, but never by less than this fraction of
  // max f: a band between two saddles at nearly the same level (ties on symmetric shapes) would
  // otherwise get a signature that grows without bound as its span vanishes.
  double span_floor_fraction = 0.02;
};

struct ReebChart {
  int id = 0;
  ChartType type = ChartType::disk;
  int lower_node = -1, upper_node = -1;  // the arc of the Reeb graph this chart is the preimage of
  double area_ratio = 0;                 // chart area / surface area
  double f_span_ratio = 0;               // f-span / max f
  std::vector<double> boundary_perimeters;  // disk: one; annulus: the shorter first
  int face_count = 0;
  int euler_characteristic = 0;
  Signature signature{};
  // Covers part of a cut's cap and is not a tip's disk reaching it (only when the analysis was
  // given cuts: a partial search's query). Not the shape's surface: partial matching leaves it out.
  bool over_cut = false;
};

struct StageTimings {
  double connectivity = 0, geodesic_setup = 0, feature_points = 0, morse_function = 0,
         critical_points = 0, reeb_graph = 0, charts = 0, signatures = 0;
  double total() const {
    return connectivity + geodesic_setup + feature_points + morse_function + critical_points +
           reeb_graph + charts + signatures;
  }
};

struct ShapeSignature {
  int genus = 0;
  double surface_area = 0;
  FeaturePoints feature_points;
  std::vector<double> f;     // the Morse function, strictly ordered
  ReebGraph reeb_graph;      // simplified; arc i is chart i
  ChartPartition partition;  // pieces of triangles -> charts, for drawing segmentations
  std::vector<ReebChart> charts;
  int unsimplified_nodes = 0;  // critical points before persistence simplification
  StageTimings timings_ms;
};

// `mesh` must be a closed oriented manifold of the given genus (as clean_mesh returns). Fails with
// "reeb_graph_inconsistent" or "reeb_loops_mismatch" if the construction's checks fail, and with
// the deadline's error once it is reached (checked at every stage and inside the geodesic ones).
// Fails with "reeb_graph_inconsistent" too if the geodesic distances are not finite (coordinates
// so large that lengths overflow: analyse_mesh_* scale the mesh first).
//
// `cuts` are the caps of a part's cut holes (a partial search's query): feature points within 1.5
// radii of a cap's centre are not tips of the shape but ends of the cut, and are dropped (unless
// fewer than two would be left; FeaturePoints::vertices then need not start with the diameter's
// ends, which diameter_start and diameter_end still name), and the charts over a cap are marked
// `over_cut`.
Result<ShapeSignature> compute_shape_signature(const TriangleMesh& mesh, int genus,
                                               const SignatureOptions& options = {},
                                               const AnalysisDeadline& deadline = {},
                                               std::span<const HoleCap> cuts = {});

// Every length (f, perimeters, the diameter) multiplied by 2^exponent and every area by
// 2^(2 × exponent), exactly: the signature of the mesh scaled by 2^exponent (saturating at the
// ends of the double range, see saturating_ldexp).
void scale_lengths(ShapeSignature& s, int exponent);

}  // namespace reebdex
