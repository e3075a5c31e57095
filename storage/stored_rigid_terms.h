// A model's rigid terms as the index keeps them (docs/storage.md, Rigid terms): its panoramic
// views (core/signatures/panoramic_views.h) and its D2 histogram, with the descriptor version
// that made them. Models stored before schema version 9 have none until a reindex.
#pragma once

#include <vector>

#include "core/matching/chart_set.h"
#include "core/pipeline/mesh_analysis.h"

namespace reebdex {

struct StoredRigidTerms {
  int version = 0;              // kPanoramaVersion of the code that made them; 0: none
  std::vector<float> panorama;  // panoramic_descriptor; empty: none
  std::vector<float> d2;        // the D2 histogram, kD2Bins values

  bool empty() const { return panorama.empty(); }
};

// The analysis's terms, of this version; none when it has no panoramic views.
StoredRigidTerms stored_rigid_terms(const MeshAnalysis& analysis);

// `set` with the terms ranking reads: those of this version only (a descriptor of another
// version is not comparable with a query's: the model ranks as one without, until reindexed).
ChartSet with_rigid_terms(ChartSet set, const StoredRigidTerms& terms);

}  // namespace reebdex
