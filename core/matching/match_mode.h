// Whether a search compares whole shapes or looks for the query as a part of each model
// (docs/matching.md, Partial similarity): `global` ranks by the collection's distance, `partial`
// by how well each model contains the query.
#pragma once

#include <optional>
#include <string_view>

#include "core/matching/distance_options.h"

namespace reebdex {

enum class MatchMode { global, partial };

const char* match_mode_name(MatchMode mode);
// "global" or "partial"; nothing for any other text.
std::optional<MatchMode> match_mode_named(std::string_view name);

// The distance a mode ranks by: the collection's own, or partial_options of it.
ModelDistanceOptions mode_distance(MatchMode mode, const ModelDistanceOptions& collection);

}  // namespace reebdex
