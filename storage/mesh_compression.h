// The uploaded mesh as stored: zlib-compressed, with its uncompressed size kept beside it so
// that decompression allocates exactly once and a damaged or forged size is caught.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/base/result.h"

namespace reebdex {

// Meshes larger than this are refused when stored, and sizes larger than this are taken for
// damage when read: decompressing must not allocate without bound.
constexpr std::int64_t kMaxStoredMeshBytes = std::int64_t(1) << 30;  // 1 GiB

// "mesh_too_large" beyond kMaxStoredMeshBytes, "out_of_memory".
Result<std::string> compress_mesh(std::string_view bytes);
// "storage_corrupt" if the data does not decompress to exactly `size` bytes.
Result<std::string> decompress_mesh(std::string_view compressed, std::int64_t size);

}  // namespace reebdex
