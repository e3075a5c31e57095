// Copies of one stored model, made by SQL on a closed index file: how the benchmarks of opening
// a large index get 10^5 to 10^6 models in minutes (bench-fill's put_model would take hours).
// The copies are whole models of the index (rows, charts, spectrum, rigid terms, checksum) with ids
// ID-0000001, ... and no stored mesh. Not for serving data: nothing else uses it.
#pragma once

#include <string>

#include "core/base/result.h"

namespace reebdex {

// Perturbed: each copy's samples multiplied by factors in [0.95, 1.05], drawn from the copy's row
// and the sample's place (as bench-ranking perturbs its fills), so that the copies are not ties.
// With buckets > 0, copy i is put in bucket b = i mod buckets: labelled LABEL-b (LABEL the
// source's) with the payload {"bucket": b, "copy": i}, so that a filter on one bucket, by label
// or by payload, keeps 1/buckets of the copies (the filter benchmarks, docs/benchmarks.md).
Result<bool> add_model_copies(const std::string& path, const std::string& collection,
                              const std::string& id, int copies, bool perturbed = false,
                              int buckets = 0);

}  // namespace reebdex
