// Pipeline options shared by the subcommands that compute signatures.
#pragma once

#include "core/pipeline/mesh_analysis.h"
#include "server/command_line.h"

namespace reebdex {

inline AnalysisOptions analysis_options(const CommandLine& line) {
  AnalysisOptions o;
  o.signature.persistence_fraction = line.number("persistence", o.signature.persistence_fraction);
  o.signature.feature_points.radius_fraction =
      line.number("feature-radius", o.signature.feature_points.radius_fraction);
  o.read.max_vertices = std::size_t(line.number("max-vertices", double(o.read.max_vertices)));
  o.clean.max_vertices = o.read.max_vertices;
  return o;
}

}  // namespace reebdex
