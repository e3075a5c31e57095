// From a mesh file or its bytes to its Reeb charts: read, clean (with repairs reported), analyse.
// The one entry point that the CLI, the indexer and the HTTP API share.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>

#include "core/base/analysis_deadline.h"
#include "core/cleaning/mesh_cleaning.h"
#include "core/pipeline/surface_repair.h"
#include "core/reading/mesh_format.h"
#include "core/reading/mesh_reader.h"
#include "core/signatures/d2_distribution.h"
#include "core/signatures/laplace_spectrum.h"
#include "core/signatures/panoramic_views.h"
#include "core/signatures/shape_signature.h"

namespace reebdex {

struct AnalysisOptions {
  ReadOptions read;
  CleanOptions clean;
  // What is done with a soup that clean_mesh refuses or loses parts of (surface_repair.h).
  RepairMode repair = RepairMode::automatic;
  WrapOptions wrap;
  SignatureOptions signature;
  SpectrumOptions spectrum;
  PanoramaOptions panorama;
  // The spectrum on a second thread, beside the signature (off: after it, on the caller's thread,
  // as `reebdex bench` times the stages one thread).
  bool spectrum_beside_signature = true;
  // Cleaned meshes with fewer vertices are midpoint-subdivided until they have this many.
  int min_vertices = 500;
  // A partial search's query (part_analysis_options): the holes filled are where the part was
  // cut, passed to the signature as cuts (compute_shape_signature), the kMaxCuts widest only.
  bool holes_are_cuts = false;
  // Meshes with more vertices (after merging equal positions) are simplified to this many before
  // cleaning, and the repair "simplified" says so: analysis time grows with the vertex count,
  // charts hardly change past it (docs/choices.md, "Simplification").
  int simplify_above = 100'000;
  // Checked after reading (bounded by the body and vertex caps) and throughout cleaning and the
  // signature; when reached, the analysis returns its error (analysis_timeout, _cancelled).
  AnalysisDeadline deadline;
};

struct MeshAnalysis {
  CleanMesh clean;
  std::optional<WrapDeviation> wrap;  // the wrap's, when the wrap was analysed
  ShapeSignature signature;
  std::vector<double> spectrum;  // laplace_beltrami_spectrum of the analysed mesh
  // The rigid term: panoramic_descriptor of the analysed mesh, and its D2 histogram (read by
  // term_agreement only). Computed beside the signature, after the spectrum.
  std::vector<float> rigid;
  D2Histogram d2{};
  double read_ms = 0, simplify_ms = 0, clean_ms = 0, spectrum_ms = 0, rigid_ms = 0;
  bool spectrum_in_parallel = false;  // computed beside the signature, on its own thread
  // The analysis's wall time: the signature and the spectrum overlap when computed side by side.
  double total_ms() const {
    const double signature_ms = signature.timings_ms.total();
    const double beside_ms = spectrum_ms + rigid_ms;
    return read_ms + simplify_ms + clean_ms +
           (spectrum_in_parallel ? std::max(signature_ms, beside_ms) : signature_ms + beside_ms);
  }
};

// The most holes of a part read as its cuts (the widest).
constexpr std::size_t kMaxCuts = 16;
// The kMaxCuts widest caps, widest first (ties in the given order): each costs a geodesic run,
// and a part is cut in a few places (a file of thousands of small holes is a scan's gaps, not
// cuts).
std::vector<HoleCap> widest_cuts(std::vector<HoleCap> caps);

// How a query of a partial search is analysed (docs/matching.md, Partial similarity): a part is
// open where it was cut, so every hole is capped, however large, rather than wrapped or refused.
AnalysisOptions part_analysis_options(AnalysisOptions options);

Result<MeshAnalysis> analyse_mesh_file(const std::string& path,
                                       const AnalysisOptions& options = {});
Result<MeshAnalysis> analyse_mesh_bytes(std::string_view bytes, MeshFormat format,
                                        const AnalysisOptions& options = {});
// For meshes built in memory (tests, benchmarks): cleaned and analysed like a file's.
Result<MeshAnalysis> analyse_polygon_soup(const PolygonSoup& soup,
                                          const AnalysisOptions& options = {});

}  // namespace reebdex
