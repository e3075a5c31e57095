#include "storage/model_check.h"

#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>

namespace reebdex {
namespace {

// Values are fed little-endian, whatever the platform, like the BLOBs; into one buffer, whose CRC
// is taken once (a CRC call per value cost three times as much).
class ChecksumFeed {
 public:
  explicit ChecksumFeed(std::size_t bytes) { buffer_.reserve(bytes); }
  void integer(std::int64_t v) { bytes(std::bit_cast<std::uint64_t>(v)); }
  void real(double v) { bytes(std::bit_cast<std::uint64_t>(v)); }
  // In one copy where the platform is little-endian: a value at a time, the panoramic views'
  // floats took half of the checksum's time in a load.
  void floats(std::span<const float> values) {
    if constexpr (std::endian::native == std::endian::little) {
      buffer_.append(reinterpret_cast<const char*>(values.data()), values.size_bytes());
    } else {
      for (float v : values) bytes(std::bit_cast<std::uint32_t>(v), 4);
    }
  }
  void samples(const Signature& samples) { floats(samples); }
  void text(std::string_view s) {
    integer(std::int64_t(s.size()));
    buffer_.append(s);
  }
  std::uint32_t value() const {
    return std::uint32_t(crc32_z(crc32_z(0L, Z_NULL, 0),
                                 reinterpret_cast<const Bytef*>(buffer_.data()), buffer_.size()));
  }

 private:
  void bytes(std::uint64_t v, int n = 8) {
    char b[8];
    if constexpr (std::endian::native == std::endian::little)
      std::memcpy(b, &v, 8);
    else
      for (int i = 0; i < n; ++i) b[i] = char((v >> (8 * i)) & 0xffu);
    buffer_.append(b, std::size_t(n));
  }
  std::string buffer_;
};

void feed_optional(ChecksumFeed& feed, const std::optional<double>& v) {
  feed.integer(v ? 1 : 0);
  if (v) feed.real(*v);
}

// A share of the surface or of f's range: at most 1, give or take rounding.
bool is_share(double v) {
  return std::isfinite(v) && v >= 0 && v <= 1 + 1e-6;
}

bool is_length(const std::optional<double>& v) {
  return !v || (std::isfinite(*v) && *v >= 0);
}

std::optional<std::string> implausible_chart(const StoredChart& c) {
  if (c.chart_id < 0 || c.face_count < 0) return "a negative id or face count";
  if (!is_share(c.area_ratio)) return "an area ratio outside [0, 1]";
  if (!is_share(c.f_span_ratio)) return "an f-span ratio outside [0, 1]";
  if (!is_length(c.perimeter_short) || !is_length(c.perimeter_long))
    return "a perimeter that is not a length";
  if (c.lower_node.value_or(0) < 0 || c.upper_node.value_or(0) < 0) return "a negative node id";
  for (float s : c.samples)
    if (!std::isfinite(s) || s < 0) return "a sample that is not a finite ratio";
  return std::nullopt;
}

}  // namespace

std::uint32_t model_checksum(std::int64_t collection_row, std::string_view id,
                             std::string_view label, std::span<const StoredChart> charts,
                             const std::vector<double>& eigenvalues,
                             const StoredRigidTerms& rigid) {
  ChecksumFeed feed(64 + id.size() + label.size() + charts.size() * (96 + 4 * kSignatureSamples) +
                    8 * eigenvalues.size() + 4 * (rigid.panorama.size() + rigid.d2.size()));
  feed.integer(collection_row);
  feed.text(id);
  feed.text(label);
  feed.integer(std::int64_t(charts.size()));
  for (const StoredChart& c : charts) {
    feed.integer(c.chart_index);
    feed.integer(c.chart_id);
    feed.integer(c.type == ChartType::disk ? 0 : 1);
    feed.integer(c.at_minimum ? 1 : 0);
    feed.real(c.area_ratio);
    feed.real(c.f_span_ratio);
    feed_optional(feed, c.perimeter_short);
    feed_optional(feed, c.perimeter_long);
    feed.integer(c.face_count);
    feed.samples(c.samples);
    // Only when stored (schema 7 on): the checksums of older rows stay what they were.
    if (c.lower_node) feed.integer(*c.lower_node);
    if (c.upper_node) feed.integer(*c.upper_node);
  }
  feed.integer(std::int64_t(eigenvalues.size()));
  for (double e : eigenvalues) feed.real(e);
  if (!rigid.empty()) {
    feed.integer(rigid.version);
    feed.integer(std::int64_t(rigid.panorama.size()));
    feed.floats(rigid.panorama);
    feed.integer(std::int64_t(rigid.d2.size()));
    feed.floats(rigid.d2);
  }
  return feed.value();
}

std::optional<std::string> implausible_values(std::span<const StoredChart> charts) {
  for (const StoredChart& c : charts)
    if (auto why = implausible_chart(c))
      return "chart " + std::to_string(c.chart_index) + ": " + *why;
  return std::nullopt;
}

}  // namespace reebdex
