// Bounds-checked reading of little- or big-endian scalars from a byte buffer, for the binary
// formats (PLY, STL, binary OFF). Every read says whether the bytes were there.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <utility>

namespace reebdex {

class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::size_t start, bool big_endian)
      : bytes_(bytes),
        pos_(start),
        swap_(big_endian != (std::endian::native == std::endian::big)) {}

  template <class T>
  bool read(T& out) {
    if (bytes_.size() - pos_ < sizeof(T)) return false;
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes_.data() + pos_, sizeof(T));
    if (swap_)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    std::memcpy(&out, raw, sizeof(T));
    pos_ += sizeof(T);
    return true;
  }

  bool skip(std::size_t n) {
    if (bytes_.size() - pos_ < n) return false;
    pos_ += n;
    return true;
  }

  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  std::string_view bytes_;
  std::size_t pos_;
  bool swap_;
};

}  // namespace reebdex
