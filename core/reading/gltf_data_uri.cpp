#include "core/reading/gltf_data_uri.h"

#include <algorithm>
#include <cstdint>

namespace reebdex {
namespace {

int base64_digit(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

// The number of '=' at the end of canonical base64 text; none if it is not canonical.
std::optional<std::size_t> base64_padding(std::string_view text) {
  if (text.size() % 4 != 0) return std::nullopt;
  std::size_t padding = 0;
  while (padding < 2 && padding < text.size() && text[text.size() - 1 - padding] == '=') ++padding;
  for (std::size_t i = 0; i + padding < text.size(); ++i)
    if (base64_digit(text[i]) < 0) return std::nullopt;
  return padding;
}

}  // namespace

std::optional<GltfDataUri> parse_gltf_data_uri(std::string_view uri) {
  if (uri.substr(0, 5) != "data:") return std::nullopt;
  const std::size_t comma = uri.find(',');
  if (comma == std::string_view::npos || comma > kMaxDataUriHeaderBytes) return std::nullopt;
  for (std::size_t i = 0; i < comma; ++i)
    if (uri[i] < 0x20 || uri[i] > 0x7e) return std::nullopt;
  GltfDataUri out;
  out.payload = uri.substr(comma + 1);
  // Assimp's reading: a media type up to the first ';' or ',', then parameters.
  for (std::size_t at = uri.find(';'); at < comma; at = uri.find(';', at + 1))
    if (uri.substr(at + 1, 6) == "base64") out.base64 = true;
  return out;
}

std::optional<std::size_t> gltf_data_uri_length(const GltfDataUri& uri) {
  if (!uri.base64) return uri.payload.size();
  const std::optional<std::size_t> padding = base64_padding(uri.payload);
  if (!padding) return std::nullopt;
  return uri.payload.size() / 4 * 3 - *padding;
}

std::optional<std::string> gltf_data_uri_bytes(const GltfDataUri& uri) {
  if (!uri.base64) return std::string(uri.payload);
  const std::optional<std::size_t> length = gltf_data_uri_length(uri);
  if (!length) return std::nullopt;
  std::string out;
  out.reserve(*length);
  const std::string_view text = uri.payload;
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k)
      v = v << 6 | std::uint32_t(std::max(0, base64_digit(text[i + k])));
    for (int k = 0; k < 3 && out.size() < *length; ++k)
      out.push_back(char(v >> (16 - 8 * k) & 0xff));
  }
  return out;
}

}  // namespace reebdex
