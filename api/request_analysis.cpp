#include "api/request_analysis.h"

#include <malloc.h>

#include <chrono>
#include <new>

namespace reebdex {
namespace {

// From this many vertices an analysis allocates and frees about 150 MB or more (a 2M-vertex one
// peaks near 1.5 GB); smaller ones leave the heap as it is, as the fast path wants.
constexpr int kLargeMeshVertices = 100'000;

// Set by the request this thread is serving (cpp-httplib serves a request on one thread).
thread_local bool t_analysed_large_mesh = false;

}  // namespace

Result<MeshAnalysis> analyse_for_request(ApiContext& ctx, std::string_view bytes, MeshFormat format,
                                         const AnalysisOptions& given, double* ms) {
  const AdmissionQueue::Place slot(*ctx.analysis_slots);
  const auto start = std::chrono::steady_clock::now();
  AnalysisOptions options = given;
  // From admission on: the time limit is the analysis's, not the queue's.
  options.deadline = AnalysisDeadline::after(ctx.max_analysis_seconds, ctx.client_gone);
  Result<MeshAnalysis> analysis = [&]() -> Result<MeshAnalysis> {
    try {
      return analyse_mesh_bytes(bytes, format, options);
    } catch (const std::bad_alloc&) {
      return make_error("out_of_memory", "not enough memory to analyse this mesh");
    }
  }();
  *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (analysis) {
    ctx.metrics.record_signature(*ms / 1000);
    if (analysis->clean.mesh.vertex_count() >= kLargeMeshVertices) t_analysed_large_mesh = true;
  } else if (analysis.error().code == "analysis_timeout") {
    ctx.metrics.record_analysis_stopped("timeout");
  } else if (analysis.error().code == "analysis_cancelled") {
    ctx.metrics.record_analysis_stopped("cancelled");
  }
  // A stopped analysis gets as far as its body's size lets it: assume it was large.
  if (!analysis && bytes.size() >= std::size_t(kLargeMeshVertices) * 12)
    t_analysed_large_mesh = true;
  return analysis;
}

void return_memory_after_request() {
  if (!t_analysed_large_mesh) return;
  t_analysed_large_mesh = false;
  malloc_trim(0);
}

}  // namespace reebdex
