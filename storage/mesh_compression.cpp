#include "storage/mesh_compression.h"

#include <zlib.h>

#include <new>

namespace reebdex {
namespace {

// The fastest level: on a TOSCA mesh (447 KB of OFF text) it takes 4 ms for 193 KB, where the
// default level 6 takes 24 ms for 164 KB. The stored mesh is only read back to rebuild the
// index, while compression is on the path of every upload.
constexpr int kCompressionLevel = Z_BEST_SPEED;

Error out_of_memory(const char* doing) {
  return make_error("out_of_memory", std::string("not enough memory to ") + doing + " the mesh");
}

Error corrupt(const std::string& why) {
  return make_error("storage_corrupt", "a stored mesh is damaged: " + why);
}

}  // namespace

Result<std::string> compress_mesh(std::string_view bytes) {
  if (std::int64_t(bytes.size()) > kMaxStoredMeshBytes) {
    return make_error("mesh_too_large", "the mesh is " + std::to_string(bytes.size()) +
                                            " bytes; at most " +
                                            std::to_string(kMaxStoredMeshBytes) + " are stored");
  }
  try {
    std::string compressed(compressBound(uLong(bytes.size())), '\0');
    uLongf size = uLongf(compressed.size());
    const int code = compress2(reinterpret_cast<Bytef*>(compressed.data()), &size,
                               reinterpret_cast<const Bytef*>(bytes.data()), uLong(bytes.size()),
                               kCompressionLevel);
    if (code == Z_MEM_ERROR) return out_of_memory("compress");
    if (code != Z_OK)
      return make_error("storage_error",
                        "compressing the mesh failed (zlib " + std::to_string(code) + ")");
    compressed.resize(size);
    return compressed;
  } catch (const std::bad_alloc&) {
    return out_of_memory("compress");
  }
}

Result<std::string> decompress_mesh(std::string_view compressed, std::int64_t size) {
  if (size < 0 || size > kMaxStoredMeshBytes)
    return corrupt("its recorded size is " + std::to_string(size) + " bytes");
  try {
    std::string bytes(std::size_t(size), '\0');
    uLongf produced = uLongf(size);
    // zlib wants a non-null output pointer even for an empty mesh.
    Bytef spare = 0;
    Bytef* out = size > 0 ? reinterpret_cast<Bytef*>(bytes.data()) : &spare;
    const int code = uncompress(out, &produced, reinterpret_cast<const Bytef*>(compressed.data()),
                                uLong(compressed.size()));
    if (code == Z_MEM_ERROR) return out_of_memory("decompress");
    if (code == Z_BUF_ERROR) return corrupt("it is larger than its recorded size, or truncated");
    if (code != Z_OK) return corrupt("zlib error " + std::to_string(code));
    if (std::int64_t(produced) != size)
      return corrupt("it decompresses to " + std::to_string(produced) + " bytes, not " +
                     std::to_string(size));
    return bytes;
  } catch (const std::bad_alloc&) {
    return out_of_memory("decompress");
  }
}

}  // namespace reebdex
