#include "storage/snapshot_file.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>

#include "storage/chart_set_record.h"

namespace reebdex {
namespace {

// The file starts with these 8 bytes and its format; a file of another format (made before the
// rigid terms, format 1 had no header) is refused whole, to be written again, never misread.
constexpr char kMagic[8] = {'R', 'B', 'X', 'S', 'N', 'A', 'P', '\0'};
constexpr std::uint32_t kFormat = 3;  // 3: the samples in 16-bit steps
constexpr std::size_t kHeaderBytes = sizeof kMagic + sizeof kFormat;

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
    append_text(record, models.id(m));
    append_text(record, models.label(m));
    append_chart_set(record, s);
    file.write(frame_of(record).data(), kFrameBytes);
    file << record;
    bytes += kFrameBytes + record.size();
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
    std::uint32_t length = 0;
    const char* record = framed_record(all.data(), at, all.size(), length);
    if (!record) return corrupt(at);
    RecordReader in(record, length);
    std::string id, label;
    ChartSet s;
    if (!in.get_text(id) || !in.get_text(label) || !in.get_chart_set(s) || !in.at_end())
      return corrupt(at);
    ids.push_back(std::move(id));
    labels.push_back(std::move(label));
    charts.push_back(std::move(s));
    at += kFrameBytes + length;
  }
  return ModelPages::from_sorted(std::move(ids), std::move(labels), std::move(charts));
}

}  // namespace reebdex
