#include "storage/stored_rigid_terms.h"

namespace reebdex {

StoredRigidTerms stored_rigid_terms(const MeshAnalysis& analysis) {
  StoredRigidTerms terms;
  if (analysis.rigid.empty()) return terms;
  terms.version = kPanoramaVersion;
  terms.panorama = analysis.rigid;
  terms.d2.assign(analysis.d2.begin(), analysis.d2.end());
  return terms;
}

ChartSet with_rigid_terms(ChartSet set, const StoredRigidTerms& terms) {
  if (terms.version != kPanoramaVersion || terms.empty()) return set;
  set.rigid.assign(terms.panorama.begin(), terms.panorama.end());
  set.d2.assign(terms.d2.begin(), terms.d2.end());
  return set;
}

}  // namespace reebdex
