#include "core/pipeline/analysis_chart_set.h"

namespace reebdex {

ChartSet analysis_chart_set(const MeshAnalysis& analysis, SampleScale scale) {
  ChartSet set = chart_set(analysis.signature, analysis.spectrum, scale);
  set.rigid.assign(analysis.rigid.begin(), analysis.rigid.end());
  if (!analysis.rigid.empty()) set.d2.assign(analysis.d2.begin(), analysis.d2.end());
  return set;
}

}  // namespace reebdex
