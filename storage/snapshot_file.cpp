#include "storage/snapshot_file.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

namespace reebdex {
namespace {

// The file starts with these 8 bytes and its format; a file of another format (made before the
// rigid terms, format 1 had no header) is refused whole, to be written again, never misread.
constexpr char kMagic[8] = {'R', 'B', 'X', 'S', 'N', 'A', 'P', '\0'};
constexpr std::uint32_t kFormat = 3;  // 3: the samples in 16-bit steps
constexpr std::size_t kHeaderBytes = sizeof kMagic + sizeof kFormat;

// The descriptor's fields one after another, no padding: 4 + 4 + 4 + 136 + 32 + 8 bytes.
constexpr std::size_t kChartBytes =
    3 * sizeof(int) + 2 * sizeof(float) + sizeof(ChartSamples) + sizeof(SignatureBlocks);

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

void put_text(std::string& out, const std::string& text) {
  put(out, std::uint32_t(text.size()));
  out += text;
}

void put_chart(std::string& out, const ChartDescriptor& c) {
  put(out, c.chart_id);
  put(out, c.area_ratio);
  put(out, c.f_span_ratio);
  put(out, c.samples);
  put(out, c.blocks);
  put(out, c.lower_node);
  put(out, c.upper_node);
}

// Reads forward through one record; false once it would read past its end.
class Reader {
 public:
  Reader(const char* at, std::size_t size) : at_(at), end_(at + size) {}
  template <class T>
  bool get(T& value) {
    if (std::size_t(end_ - at_) < sizeof value) return false;
    std::memcpy(&value, at_, sizeof value);
    at_ += sizeof value;
    return true;
  }
  bool get_text(std::string& text) {
    std::uint32_t n = 0;
    if (!get(n) || std::size_t(end_ - at_) < n) return false;
    text.assign(at_, n);
    at_ += n;
    return true;
  }
  bool get_floats(std::pmr::vector<float>& values, std::uint32_t n) {
    if (std::size_t(end_ - at_) / sizeof(float) < n) return false;
    values.resize(n);
    for (float& x : values)
      if (!get(x)) return false;
    return true;
  }
  bool get_charts(std::pmr::vector<ChartDescriptor>& charts, std::uint32_t n) {
    if (std::size_t(end_ - at_) / kChartBytes < n) return false;
    charts.resize(n);
    for (ChartDescriptor& c : charts)
      if (!get(c.chart_id) || !get(c.area_ratio) || !get(c.f_span_ratio) || !get(c.samples) ||
          !get(c.blocks) || !get(c.lower_node) || !get(c.upper_node))
        return false;
    return true;
  }

 private:
  const char* at_;
  const char* end_;
};

bool has_header(const std::string& file) {
  std::uint32_t format = 0;
  if (file.size() < kHeaderBytes || std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
    return false;
  std::memcpy(&format, file.data() + sizeof kMagic, sizeof format);
  return format == kFormat;
}

}  // namespace

Result<std::size_t> write_snapshot_file(const ModelPages& models, const std::string& path) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) return make_error("io_error", "cannot write " + path);
  file.write(kMagic, sizeof kMagic);
  file.write(reinterpret_cast<const char*>(&kFormat), sizeof kFormat);
  std::string record;
  std::size_t bytes = kHeaderBytes;
  for (std::size_t m = 0; m < models.size(); ++m) {
    const ChartSet& s = models.charts(m);
    record.clear();
    put_text(record, models.id(m));
    put_text(record, models.label(m));
    put(record, std::uint32_t(s.minimum_disks));
    put(record, std::uint32_t(s.disks.size()));
    put(record, std::uint32_t(s.annuli.size()));
    for (const std::pmr::vector<float>* values : {&s.log_spectrum, &s.rigid, &s.d2}) {
      put(record, std::uint32_t(values->size()));
      for (float x : *values) put(record, x);
    }
    for (const ChartDescriptor& c : s.disks) put_chart(record, c);
    for (const ChartDescriptor& c : s.annuli) put_chart(record, c);
    const auto crc =
        std::uint32_t(crc32_z(0, reinterpret_cast<const Bytef*>(record.data()), record.size()));
    const auto length = std::uint32_t(record.size());
    file.write(reinterpret_cast<const char*>(&length), sizeof length);
    file.write(reinterpret_cast<const char*>(&crc), sizeof crc);
    file << record;
    bytes += record.size() + 8;
  }
  if (!file.flush()) return make_error("io_error", "cannot write " + path);
  return bytes;
}

Result<ModelPages> read_snapshot_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return make_error("io_error", "cannot read " + path);
  const std::string all((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::vector<std::string> ids, labels;
  std::vector<ChartSet> charts;
  const auto corrupt = [&](std::size_t at) {
    return make_error("storage_corrupt", path + ": a damaged record at byte " + std::to_string(at));
  };
  if (!has_header(all))
    return make_error("storage_corrupt", path + ": not a snapshot file of format " +
                                             std::to_string(kFormat) + " (write it again)");
  for (std::size_t at = kHeaderBytes; at < all.size();) {
    std::uint32_t length = 0, crc = 0;
    if (all.size() - at < 8) return corrupt(at);
    std::memcpy(&length, all.data() + at, 4);
    std::memcpy(&crc, all.data() + at + 4, 4);
    if (all.size() - at - 8 < length) return corrupt(at);
    const char* record = all.data() + at + 8;
    if (std::uint32_t(crc32_z(0, reinterpret_cast<const Bytef*>(record), length)) != crc)
      return corrupt(at);
    Reader in(record, length);
    std::string id, label;
    std::uint32_t minimum = 0, disks = 0, annuli = 0, spectrum = 0, rigid = 0, d2 = 0;
    ChartSet s;
    bool whole = in.get_text(id) && in.get_text(label) && in.get(minimum) && in.get(disks) &&
                 in.get(annuli) && in.get(spectrum) && in.get_floats(s.log_spectrum, spectrum) &&
                 in.get(rigid) && in.get_floats(s.rigid, rigid) && in.get(d2) &&
                 in.get_floats(s.d2, d2);
    whole = whole && in.get_charts(s.disks, disks) && in.get_charts(s.annuli, annuli) &&
            minimum <= disks;
    if (!whole) return corrupt(at);
    s.minimum_disks = minimum;
    ids.push_back(std::move(id));
    labels.push_back(std::move(label));
    charts.push_back(std::move(s));
    at += 8 + length;
  }
  return ModelPages::from_sorted(std::move(ids), std::move(labels), std::move(charts));
}

}  // namespace reebdex
