// Everything a model write stores, computed before the write lock is taken (hashing and
// compressing a mesh takes milliseconds that other writers need not wait for).
#pragma once

#include <optional>
#include <vector>

#include "core/base/result.h"
#include "core/matching/chart_set.h"
#include "storage/model_index.h"
#include "storage/model_table.h"
#include "storage/stored_chart.h"

namespace reebdex {

struct PreparedModel {
  ModelRow row;
  std::vector<StoredChart> charts;
  std::vector<double> spectrum;                       // the eigenvalues; empty: none
  StoredRigidTerms rigid;                             // empty: none
  std::string thumbnail_png;                          // empty: none
  std::optional<SharedPayload> payload;               // ModelToStore::payload
  bool unless_content_stored = false;                 // ModelToStore::unless_content_stored
  std::optional<CollectionVersion> prepared_against;  // checked by the write when set
};

// "invalid_name" for a bad id or label, "mesh_too_large", "storage_error" without an analysis.
Result<PreparedModel> prepare_model(const ModelToStore& model);

}  // namespace reebdex
