#include "storage/chart_set_record.h"

#include <zlib.h>

namespace reebdex {
namespace {

// The descriptor's fields one after another: 4 + 4 + 4 + 136 + 32 + 8 bytes.
constexpr std::size_t kChartBytes =
    3 * sizeof(int) + 2 * sizeof(float) + sizeof(ChartSamples) + sizeof(SignatureBlocks);

void append_chart(std::string& out, const ChartDescriptor& c) {
  append_value(out, c.chart_id);
  append_value(out, c.area_ratio);
  append_value(out, c.f_span_ratio);
  append_value(out, c.samples);
  append_value(out, c.blocks);
  append_value(out, c.lower_node);
  append_value(out, c.upper_node);
}

}  // namespace

std::array<char, kFrameBytes> frame_of(std::string_view record) {
  const auto length = std::uint32_t(record.size());
  const auto crc =
      std::uint32_t(crc32_z(0, reinterpret_cast<const Bytef*>(record.data()), record.size()));
  std::array<char, kFrameBytes> frame;
  std::memcpy(frame.data(), &length, 4);
  std::memcpy(frame.data() + 4, &crc, 4);
  return frame;
}

const char* framed_record(const char* base, std::size_t at, std::size_t end,
                          std::uint32_t& length) {
  std::uint32_t crc = 0;
  if (end < at || end - at < kFrameBytes) return nullptr;
  std::memcpy(&length, base + at, 4);
  std::memcpy(&crc, base + at + 4, 4);
  if (end - at - kFrameBytes < length) return nullptr;
  const char* record = base + at + kFrameBytes;
  return std::uint32_t(crc32_z(0, reinterpret_cast<const Bytef*>(record), length)) == crc ? record
                                                                                          : nullptr;
}

void append_text(std::string& out, const std::string& text) {
  append_value(out, std::uint32_t(text.size()));
  out += text;
}

void append_chart_set(std::string& out, const ChartSet& s) {
  append_value(out, std::uint32_t(s.minimum_disks));
  append_value(out, std::uint32_t(s.disks.size()));
  append_value(out, std::uint32_t(s.annuli.size()));
  for (const std::pmr::vector<float>* values : {&s.log_spectrum, &s.rigid, &s.d2}) {
    append_value(out, std::uint32_t(values->size()));
    out.append(reinterpret_cast<const char*>(values->data()), values->size() * sizeof(float));
  }
  for (const ChartDescriptor& c : s.disks) append_chart(out, c);
  for (const ChartDescriptor& c : s.annuli) append_chart(out, c);
}

bool RecordReader::get_text(std::string& text) {
  std::uint32_t n = 0;
  if (!get(n) || std::size_t(end_ - at_) < n) return false;
  text.assign(at_, n);
  at_ += n;
  return true;
}

bool RecordReader::get_floats(std::pmr::vector<float>& values, std::uint32_t n) {
  if (std::size_t(end_ - at_) / sizeof(float) < n) return false;
  values.resize(n);
  // An empty vector's data() may be null, which memcpy may not be given even for no bytes.
  if (n > 0) std::memcpy(values.data(), at_, n * sizeof(float));
  at_ += n * sizeof(float);
  return true;
}

bool RecordReader::get_charts(std::pmr::vector<ChartDescriptor>& charts, std::uint32_t n) {
  if (std::size_t(end_ - at_) / kChartBytes < n) return false;
  charts.resize(n);
  for (ChartDescriptor& c : charts)
    if (!get(c.chart_id) || !get(c.area_ratio) || !get(c.f_span_ratio) || !get(c.samples) ||
        !get(c.blocks) || !get(c.lower_node) || !get(c.upper_node))
      return false;
  return true;
}

bool RecordReader::get_chart_set(ChartSet& s) {
  std::uint32_t minimum = 0, disks = 0, annuli = 0, spectrum = 0, rigid = 0, d2 = 0;
  const bool whole = get(minimum) && get(disks) && get(annuli) && get(spectrum) &&
                     get_floats(s.log_spectrum, spectrum) && get(rigid) &&
                     get_floats(s.rigid, rigid) && get(d2) && get_floats(s.d2, d2) &&
                     get_charts(s.disks, disks) && get_charts(s.annuli, annuli) && minimum <= disks;
  s.minimum_disks = minimum;
  return whole;
}

}  // namespace reebdex
