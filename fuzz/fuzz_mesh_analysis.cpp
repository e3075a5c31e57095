// libFuzzer target: arbitrary bytes through the whole pipeline the API runs on an upload
// (analyse_mesh_bytes: format sniffing, reading, cleaning and repairs, the Reeb chart signature),
// with small vertex caps so that one input takes milliseconds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/pipeline/mesh_analysis.h"
#include "fuzz/fuzz_contract.h"

namespace reebdex {
namespace {

AnalysisOptions small_mesh_options() {
  AnalysisOptions options;
  options.read.max_vertices = 400;
  options.read.max_faces = 1'000;
  options.min_vertices = 40;  // still subdivides a tetrahedron (4, 10, 34, 130 vertices)
  return options;
}

void check_analysis(const MeshAnalysis& analysis) {
  fuzz_require(analysis.clean.mesh.vertex_count() > 0, "an analysed mesh has vertices");
  fuzz_require(analysis.clean.genus >= 0, "the genus is not negative");
  fuzz_require(
      std::isfinite(analysis.signature.surface_area) && analysis.signature.surface_area > 0,
      "the surface area is finite and positive");
  for (const ReebChart& chart : analysis.signature.charts) {
    fuzz_require(std::isfinite(chart.area_ratio) && std::isfinite(chart.f_span_ratio),
                 "chart ratios are finite");
    for (double value : chart.signature)
      fuzz_require(std::isfinite(value), "signatures are finite");
  }
}

}  // namespace
}  // namespace reebdex

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace reebdex;
  static const AnalysisOptions options = small_mesh_options();
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const Result<MeshAnalysis> analysis = analyse_mesh_bytes(bytes, MeshFormat::unknown, options);
  if (analysis) {
    check_analysis(*analysis);
  } else {
    const std::string_view code = analysis.error().code;
    // A mesh, however broken, is the client's problem (4xx), never an internal error: the reeb_
    // codes are the construction's own checks failing.
    fuzz_require(code.starts_with("mesh_") || code == "out_of_memory",
                 "a mesh fails only with a mesh_ code");
  }
  return 0;
}
