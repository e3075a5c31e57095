// PNG files in memory, by libpng (its simplified API): the thumbnails' format, which every browser
// shows and which compresses flat chart colours to a few kilobytes.
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/drawing/chart_raster.h"

namespace reebdex {

// "png_failed" with libpng's message if it could not encode (never for a well-formed image).
Result<std::string> png_bytes(const RgbaImage& image);

}  // namespace reebdex
