// Command-line choice of the model distance's open parameters (docs/matching.md, Model distance).
#pragma once

#include "core/base/result.h"
#include "core/matching/model_distance.h"
#include "server/command_line.h"

namespace reebdex {

// --chart-metric l1|log, --unmatched free|constant|neutral, --unmatched-price X,
// --no-area-weight, --normalise, --split-disks, --attribute-weight W.
inline Result<ModelDistanceOptions> matching_options(const CommandLine& line) {
  ModelDistanceOptions o;
  if (auto m = line.value("chart-metric")) {
    if (*m == "l1")
      o.metric = ChartMetric::signature_l1;
    else if (*m == "log")
      o.metric = ChartMetric::signature_log_l1;
    else
      return make_error("usage", "--chart-metric is l1 or log");
  }
  if (auto u = line.value("unmatched")) {
    if (*u == "free")
      o.unmatched = UnmatchedCost::free;
    else if (*u == "constant")
      o.unmatched = UnmatchedCost::constant;
    else if (*u == "neutral")
      o.unmatched = UnmatchedCost::neutral;
    else
      return make_error("usage", "--unmatched is free, constant or neutral");
  }
  o.unmatched_price = line.number("unmatched-price", o.unmatched_price);
  o.area_weighted = !line.has("no-area-weight");
  o.split_disks_by_extremum = line.has("split-disks");
  o.attribute_weight = line.number("attribute-weight", o.attribute_weight);
  o.normalise_by_charts = line.has("normalise");
  return o;
}

}  // namespace reebdex
