// One mesh analysed for a request: it waits its turn in the admission queue, runs under the
// daemon's time limit and is abandoned once its client has gone (either frees its place at
// once and is counted in the metrics), and the memory a large one leaves free is given back.
#pragma once

#include <string_view>

#include "api/routes.h"
#include "core/pipeline/mesh_analysis.h"

namespace reebdex {

// `ms` gets the analysis's own time (not the wait for a place). The options' deadline is the
// daemon's own.
Result<MeshAnalysis> analyse_for_request(ApiContext& ctx, std::string_view bytes, MeshFormat format,
                                         const AnalysisOptions& options, double* ms);

// Called once the response is sent: if this thread's request analysed a large mesh, hands the
// heap's free memory back to the system (main() has glibc keep up to 1 GiB of it, for speed).
void return_memory_after_request();

}  // namespace reebdex
