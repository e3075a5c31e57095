// libFuzzer target: arbitrary bytes as the chart set of a record of the charts companion or the
// snapshot file, and as their frames (storage/chart_set_record.h): the decoder a start runs over a
// file beside the index once its header names the index's generation and this build. Besides the
// sanitizers: a chart set read holds no more minimum disks than disks and writes back as the very
// bytes it was read from, which read back whole, and every framed record found lies within the
// bytes. (The fields before a record's chart set, its id, label and payload, are read by the same
// RecordReader::get_text, not fuzzed here.)
#include <cstddef>
#include <cstdint>
#include <memory_resource>
#include <string>
#include <string_view>

#include "fuzz/fuzz_contract.h"
#include "storage/chart_set_record.h"

namespace reebdex {
namespace {

void fuzz_chart_set_record(std::string_view bytes) {
  // As the companion places them: on a resource other than the heap.
  std::pmr::monotonic_buffer_resource arena;
  ChartSet set = placed_in(ChartSet{}, &arena);
  RecordReader reader(bytes.data(), bytes.size());
  if (reader.get_chart_set(set)) {
    fuzz_require(set.minimum_disks <= set.disks.size(), "no more minimum disks than disks");
    std::string again;
    append_chart_set(again, set);
    fuzz_require(bytes.substr(0, again.size()) == again,
                 "a chart set read writes back as the bytes it was read from");
    // And those bytes are read whole, no more: a decoder reading a field the encoder does not
    // write would pass the prefix check above.
    ChartSet reread = placed_in(ChartSet{}, &arena);
    RecordReader whole(again.data(), again.size());
    fuzz_require(whole.get_chart_set(reread) && whole.at_end(),
                 "a chart set written reads back to its last byte");
  }
  std::size_t at = 0;
  std::uint32_t length = 0;
  while (const char* record = framed_record(bytes.data(), at, bytes.size(), length)) {
    fuzz_require(record + length <= bytes.data() + bytes.size(),
                 "a framed record within the bytes");
    at += kFrameBytes + length;
  }
}

}  // namespace
}  // namespace reebdex

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  reebdex::fuzz_chart_set_record(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
