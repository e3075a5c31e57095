// data: URIs in a glTF, read as Assimp 5.2 reads them (glTFCommon's ParseDataURI and
// DecodeBase64), so that the length we check a buffer against is the length Assimp will hold.
// Only a plain form is accepted: Assimp keeps the header's offsets in signed chars and treats a
// uri whose first byte is 0x10 as already parsed, so a long or odd header would make it read
// bytes outside the string.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace reebdex {

struct GltfDataUri {
  bool base64 = false;
  std::string_view payload;  // after the first ','
};

// The longest header ("data:" up to the first ',') accepted.
constexpr std::size_t kMaxDataUriHeaderBytes = 100;

// The uri as a data: URI: "data:" exactly (lower case, first), a header of printable ASCII of at
// most kMaxDataUriHeaderBytes up to a ','. base64 when a ';' parameter starts with "base64".
std::optional<GltfDataUri> parse_gltf_data_uri(std::string_view uri);

// The bytes the URI holds: the payload itself, or its base64 decoding; none if the base64 is not
// canonical (a length that is not a multiple of 4, a character outside the alphabet, '=' other
// than at the end), which Assimp would decode to other bytes or refuse.
std::optional<std::size_t> gltf_data_uri_length(const GltfDataUri& uri);
std::optional<std::string> gltf_data_uri_bytes(const GltfDataUri& uri);

}  // namespace reebdex
