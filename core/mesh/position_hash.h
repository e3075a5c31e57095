// A hash of a position's exact coordinates, for merging vertices at equal positions.
#pragma once

#include <bit>
#include <cstdint>

#include "core/base/index_deduplicator.h"
#include "core/mesh/mesh.h"

namespace reebdex {

// Adding 0.0 turns -0.0 into +0.0: they compare equal and must hash alike.
inline std::uint64_t coordinate_bits(double x) {
  return std::bit_cast<std::uint64_t>(x + 0.0);
}

inline std::uint64_t position_hash(Vec3 p) {
  return mix_hash(coordinate_bits(p.x) ^
                  mix_hash(coordinate_bits(p.y) ^ mix_hash(coordinate_bits(p.z))));
}

inline bool same_position(Vec3 a, Vec3 b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

}  // namespace reebdex
