#include "core/pipeline/surface_repair.h"

#include <string>
#include <utility>

#include "core/reading/soup_validation.h"

namespace reebdex {
namespace {

bool wrap_mends(const Result<CleanMesh>& clean) {
  if (clean) return clean->dropped_area_fraction >= kWrapDroppedAreaFraction;
  const std::string& code = clean.error().code;
  return code == "mesh_not_manifold" || code == "mesh_open" || code == "mesh_not_orientable";
}

Result<RepairedSurface> wrap_and_clean(PolygonSoup&& soup, const CleanOptions& clean_options,
                                       const WrapOptions& options,
                                       const AnalysisDeadline& deadline) {
  auto wrapped = wrap_soup(soup, options, deadline);
  std::vector<Repair> repairs = std::move(soup.reading_repairs);
  soup = PolygonSoup{};
  if (!wrapped) return wrapped.error();
  // The reader's repairs, then the wrap's: clean_mesh reports a soup's own repairs first.
  PolygonSoup wrap = polygon_soup(std::move(wrapped->mesh));
  repairs.insert(repairs.end(), wrapped->repairs.begin(), wrapped->repairs.end());
  wrap.reading_repairs = std::move(repairs);
  auto clean = clean_mesh(wrap, clean_options, deadline);
  if (!clean) return clean.error();
  RepairedSurface out;
  out.clean = std::move(*clean);
  out.clean.dropped_area_fraction = wrapped->dropped_area_fraction;
  out.wrap = wrapped->deviation;
  return out;
}

}  // namespace

Result<RepairedSurface> clean_or_wrap(PolygonSoup&& soup, const CleanOptions& clean,
                                      RepairMode mode, const WrapOptions& wrap,
                                      const AnalysisDeadline& deadline) {
  if (mode == RepairMode::wrap) {
    if (auto error = validate_soup(soup, clean.max_vertices)) return *error;
    return wrap_and_clean(std::move(soup), clean, wrap, deadline);
  }
  auto cleaned = clean_mesh(soup, clean, deadline);
  if (mode == RepairMode::automatic && wrap_mends(cleaned)) {
    cleaned = Error{};  // its mesh is not needed any more: freed before the wrap
    return wrap_and_clean(std::move(soup), clean, wrap, deadline);
  }
  soup = PolygonSoup{};
  if (!cleaned) return cleaned.error();
  return RepairedSurface{std::move(*cleaned), std::nullopt};
}

}  // namespace reebdex
