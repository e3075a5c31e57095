// Finds, for each index into some array, the first earlier index whose element is equal: an
// open-addressing hash set that stores only indices (4 bytes a slot), the hash and equality being
// those of the elements. Used to merge equal vertex positions and to find repeated faces.
// Deterministic: the answer depends only on the order of insertion, never on hash order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace reebdex {

// Finaliser of splitmix64: cheap and mixes all bits, so structured keys spread well.
inline std::uint64_t mix_hash(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

template <class Hash, class Equal>
class IndexDeduplicator {
 public:
  // At most `capacity` indices will be inserted; the table never grows.
  IndexDeduplicator(std::size_t capacity, Hash hash, Equal equal) : hash_(hash), equal_(equal) {
    std::size_t size = 16;
    while (size < 2 * capacity) size *= 2;
    slots_.assign(size, -1);
  }

  // The first inserted index equal to `index`; inserts `index` (and returns it) if there is none.
  int find_or_insert(int index) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash_(index) & mask;; i = (i + 1) & mask) {
      if (slots_[i] < 0) return slots_[i] = index;
      if (equal_(slots_[i], index)) return slots_[i];
    }
  }

 private:
  Hash hash_;
  Equal equal_;
  std::vector<int> slots_;
};

}  // namespace reebdex
