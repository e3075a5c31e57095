// Floats as stored in BLOBs: little-endian IEEE float32 or float64, the same bytes on every
// platform, so that an index file (or a copy of it on a replica) reads back the very values that
// were written. The charts' samples, the spectra and the rigid terms are all stored this way.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace reebdex {

template <class Float>
using FloatBits = std::conditional_t<sizeof(Float) == 4, std::uint32_t, std::uint64_t>;

template <class Float>
std::string encode_little_endian(std::span<const Float> values) {
  static_assert((sizeof(Float) == 4 || sizeof(Float) == 8) && std::numeric_limits<Float>::is_iec559,
                "stored as IEEE float32 or float64");
  std::string blob(values.size() * sizeof(Float), '\0');
  if constexpr (std::endian::native == std::endian::little) {  // the stored bytes as they are
    if (!values.empty()) std::memcpy(blob.data(), values.data(), blob.size());
    return blob;
  }
  for (std::size_t k = 0; k < values.size(); ++k) {
    const auto bits = std::bit_cast<FloatBits<Float>>(values[k]);
    for (std::size_t byte = 0; byte < sizeof(Float); ++byte)
      blob[sizeof(Float) * k + byte] = static_cast<char>((bits >> (8 * byte)) & 0xffu);
  }
  return blob;
}

// Fills `out` from a BLOB of exactly out.size() values; false (out untouched) for another length.
template <class Float>
bool decode_little_endian(std::string_view blob, std::span<Float> out) {
  if (blob.size() != out.size() * sizeof(Float)) return false;
  // One copy where the platform is little-endian: byte by byte, the samples' decoding was 6 %
  // of the reading thread's time in a load.
  if constexpr (std::endian::native == std::endian::little) {
    if (!out.empty()) std::memcpy(out.data(), blob.data(), blob.size());
    return true;
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    FloatBits<Float> bits = 0;
    for (std::size_t byte = 0; byte < sizeof(Float); ++byte)
      bits |= FloatBits<Float>(static_cast<unsigned char>(blob[sizeof(Float) * k + byte]))
              << (8 * byte);
    out[k] = std::bit_cast<Float>(bits);
  }
  return true;
}

// As many values as the BLOB holds; none for a length that is not a whole number of them.
template <class Float>
std::optional<std::vector<Float>> decode_little_endian(std::string_view blob) {
  if (blob.size() % sizeof(Float) != 0) return std::nullopt;
  std::vector<Float> values(blob.size() / sizeof(Float));
  decode_little_endian(blob, std::span<Float>(values));
  return values;
}

}  // namespace reebdex
