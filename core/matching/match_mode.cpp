#include "core/matching/match_mode.h"

namespace reebdex {

const char* match_mode_name(MatchMode mode) {
  return mode == MatchMode::partial ? "partial" : "global";
}

std::optional<MatchMode> match_mode_named(std::string_view name) {
  if (name == "global") return MatchMode::global;
  if (name == "partial") return MatchMode::partial;
  return std::nullopt;
}

ModelDistanceOptions mode_distance(MatchMode mode, const ModelDistanceOptions& collection) {
  return mode == MatchMode::partial ? partial_options(collection) : collection;
}

}  // namespace reebdex
