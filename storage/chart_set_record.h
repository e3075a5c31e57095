// A model's chart set as bytes, as ranking holds it (samples in their metric's scale and 16-bit
// steps, block means, spectrum, rigid terms): the records of the snapshot file (bench-open) and
// of the charts companion (storage/chart_companion.h). Native byte order, no padding; each file
// frames its records with a length and a CRC-32 and says its format in its header.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "core/matching/chart_set.h"

namespace reebdex {

template <class T>
void append_value(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}
void append_text(std::string& out, const std::string& text);
void append_chart_set(std::string& out, const ChartSet& set);

// How both files frame a record: its length and its CRC-32 (zlib's), then its bytes.
constexpr std::size_t kFrameBytes = 8;
std::array<char, kFrameBytes> frame_of(std::string_view record);
// The record framed at `at`, its length and CRC-32 checked against the bytes up to `end`;
// nullptr when it would pass `end` or its CRC-32 does not hold.
const char* framed_record(const char* base, std::size_t at, std::size_t end, std::uint32_t& length);

// Reads forward through one record; false once a read would pass its end.
class RecordReader {
 public:
  RecordReader(const char* at, std::size_t size) : at_(at), end_(at + size) {}
  template <class T>
  bool get(T& value) {
    if (std::size_t(end_ - at_) < sizeof value) return false;
    std::memcpy(&value, at_, sizeof value);
    at_ += sizeof value;
    return true;
  }
  bool get_text(std::string& text);
  // A chart set appended by append_chart_set, into `set` (empty, its vectors on the resource they
  // are to be allocated from: placed_in(ChartSet{}, resource)); false for counts that do not hold
  // (more minimum disks than disks, more values than bytes).
  bool get_chart_set(ChartSet& set);
  bool at_end() const { return at_ == end_; }

 private:
  bool get_floats(std::pmr::vector<float>& values, std::uint32_t n);
  bool get_charts(std::pmr::vector<ChartDescriptor>& charts, std::uint32_t n);
  const char* at_;
  const char* end_;
};

}  // namespace reebdex
