// What the commands say on stderr once an index is open: that it is read-only and why, and the
// damaged models left out of ranking (docs/storage.md, Damage), the first few by name.
#pragma once

#include <string>

#include "storage/model_index.h"

namespace reebdex {

void report_opening(const ModelIndex& index, const std::string& db, const std::string& command);

}  // namespace reebdex
