// Which surface is analysed: the soup cleaned exactly (clean_mesh), or its volumetric wrap
// (core/wrapping) when cleaning cannot mend it, as the repair mode says.
#pragma once

#include <optional>

#include "core/base/analysis_deadline.h"
#include "core/base/result.h"
#include "core/cleaning/mesh_cleaning.h"
#include "core/mesh/mesh.h"
#include "core/wrapping/volumetric_wrap.h"

namespace reebdex {

enum class RepairMode {
  strict,     // clean_mesh only: its refusals are the analysis's
  automatic,  // clean_mesh; the wrap for what it refuses or for parts it drops (see below)
  wrap,       // always the wrap
};

// In automatic mode a mesh is wrapped when clean_mesh refuses it for a defect no local repair
// mends (mesh_not_manifold, mesh_open, mesh_not_orientable), or when the components it dropped
// held at least this share of the area (a car's wheels; TOSCA's specks of a few faces stay
// below it).
inline constexpr double kWrapDroppedAreaFraction = 0.01;

struct RepairedSurface {
  CleanMesh clean;
  std::optional<WrapDeviation> wrap;  // set when the wrap was analysed
};

// Frees the soup as soon as it is no longer needed (before the wrap's clean_mesh, and, in
// automatic mode, once the exact path has succeeded).
Result<RepairedSurface> clean_or_wrap(PolygonSoup&& soup, const CleanOptions& clean,
                                      RepairMode mode, const WrapOptions& wrap,
                                      const AnalysisDeadline& deadline);

}  // namespace reebdex
