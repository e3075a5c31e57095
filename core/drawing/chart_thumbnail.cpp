#include "core/drawing/chart_thumbnail.h"

#include "core/drawing/chart_raster.h"
#include "core/drawing/png_bytes.h"

namespace reebdex {

Result<std::string> chart_thumbnail_png(const TriangleMesh& mesh, const ShapeSignature& signature,
                                        int pixels) {
  return png_bytes(chart_raster(mesh, signature.f, signature.partition, pixels));
}

}  // namespace reebdex
