// What ranking keeps of an analysis: its charts with every term beside them (the spectrum, the
// panoramic views and the D2 histogram), for queries and for the models an index stores alike.
#pragma once

#include "core/matching/chart_set.h"
#include "core/pipeline/mesh_analysis.h"

namespace reebdex {

ChartSet analysis_chart_set(const MeshAnalysis& analysis, SampleScale scale = SampleScale::log);

}  // namespace reebdex
