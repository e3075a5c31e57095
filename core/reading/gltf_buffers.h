// Making a .gltf self-contained: its buffers may be separate files (a .bin next to it), but a
// model's stored bytes must be enough to read it again (a reindex re-reads them), so the files
// are embedded as base64 data: URIs when the .gltf is read from disk. Images, textures and
// samplers are dropped then: reebdex reads geometry only.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "core/base/result.h"

namespace reebdex {

// The bytes a buffer's (percent-decoded) uri names, or an error naming it.
using GltfBufferLoader = std::function<Result<std::string>(const std::string& uri)>;

// The glTF with every external buffer embedded (and images, textures and samplers dropped);
// the bytes unchanged when no buffer is external. Each file is embedded once, so that the
// embedded bytes are at most the files' own: 200 buffers naming one 1 MiB part would otherwise
// be 270 MB of base64. Errors: "mesh_parse_error" (JSON refused by parse_gltf_json, gltf_json.h),
// "mesh_expansion_limit" (a file named by two buffers), and the loader's.
Result<std::string> embed_gltf_buffers(std::string_view gltf, const GltfBufferLoader& load);

// Loads uris relative to `folder`; refuses absolute paths, schemes, "..", "." and empty segments
// ("mesh_buffer_missing", naming the uri), and files that cannot be read (the same code).
GltfBufferLoader folder_buffer_loader(std::string folder);

}  // namespace reebdex
