// A model's thumbnail: its Reeb charts drawn at kThumbnailPixels square (chart_raster) as a PNG,
// made once when the model is analysed and stored with it.
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/signatures/shape_signature.h"

namespace reebdex {

constexpr int kThumbnailPixels = 128;

// "png_failed" if libpng could not encode it.
Result<std::string> chart_thumbnail_png(const TriangleMesh& mesh, const ShapeSignature& signature,
                                        int pixels = kThumbnailPixels);

}  // namespace reebdex
