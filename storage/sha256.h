// SHA-256 (FIPS 180-4) of a byte string, for content hashes: the indexer skips a file whose
// hash is already stored. sha256_hex is declared in storage/model_index.h.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace reebdex {

using Sha256Digest = std::array<std::uint8_t, 32>;

Sha256Digest sha256(std::string_view bytes);

}  // namespace reebdex
