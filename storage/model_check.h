// What guards a stored model against damage (docs/storage.md, Damage): a CRC-32 of everything
// ranking reads of it (its collection, id, label, charts, eigenvalues and rigid terms), written
// with the model and recomputed when the snapshot loads, and the value checks that refuse what no
// analysis gives (a NaN sample, a negative area). A model failing either is left out of ranking and
// reported, never served.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "storage/stored_chart.h"
#include "storage/stored_rigid_terms.h"

namespace reebdex {

// Over a canonical encoding of the values (not SQLite's bytes), so that it reads the same from
// any copy of the file. Rigid terms are fed only when there are some (schema 9 on): the checksums
// of models stored before stay what they were.
std::uint32_t model_checksum(std::int64_t collection_row, std::string_view id,
                             std::string_view label, std::span<const StoredChart> charts,
                             const std::vector<double>& eigenvalues,
                             const StoredRigidTerms& rigid = {});

// Why the values cannot be a model's ("chart 3: a sample is not a finite number"), if they cannot.
std::optional<std::string> implausible_values(std::span<const StoredChart> charts);

}  // namespace reebdex
