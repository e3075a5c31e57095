// A chart set as the charts companion and the snapshot file hold it: written and read back it is
// the same set to the bit, with or without charts, spectrum and views; a record cut short at any
// length, or with counts its bytes cannot hold, is refused rather than read past; a frame whose
// length or CRC-32 does not hold is not a record.
#include <gtest/gtest.h>

#include <memory_resource>
#include <optional>
#include <random>
#include <string>

#include "storage/chart_set_record.h"
#include "support/ranking_fixtures.h"

namespace reebdex {
namespace {

std::string bytes_of(const ChartSet& set) {
  std::string out;
  append_chart_set(out, set);
  return out;
}

// The set read from the whole of `bytes`, placed on `resource` (constructed there: a set assigned
// would keep the memory of the one it replaces).
std::optional<ChartSet> read_back(const std::string& bytes, std::pmr::memory_resource* resource) {
  ChartSet set = placed_in(ChartSet{}, resource);
  RecordReader reader(bytes.data(), bytes.size());
  if (!reader.get_chart_set(set) || !reader.at_end()) return std::nullopt;
  return set;
}

TEST(ChartSetRecord, ASetReadsBackToTheBit) {
  std::mt19937 rng(11);
  std::pmr::monotonic_buffer_resource arena;
  for (int i = 0; i < 50; ++i) {
    ChartSet set = random_set(rng, i % 5 != 0);
    set.d2 = {0.25f, 0.5f, 0.25f};
    const std::string bytes = bytes_of(set);
    const std::optional<ChartSet> back = read_back(bytes, &arena);
    ASSERT_TRUE(back) << "set " << i;
    EXPECT_EQ(bytes_of(*back), bytes);
    EXPECT_EQ(back->minimum_disks, set.minimum_disks);
    EXPECT_EQ(back->disks.size(), set.disks.size());
    EXPECT_EQ(back->annuli.size(), set.annuli.size());
    EXPECT_EQ(back->disks.get_allocator().resource(), &arena) << "placed where it was asked";
  }
}

// A model without charts, spectrum or views reads back. (fuzz_chart_set_record's first finding
// was here: an empty vector's null data handed to memcpy, which this build, without sanitizers,
// cannot see; the fuzz stage replays its seed empty.bin under UndefinedBehaviorSanitizer.)
TEST(ChartSetRecord, AnEmptySetReadsBack) {
  std::pmr::monotonic_buffer_resource arena;
  const std::string bytes = bytes_of(ChartSet{});
  EXPECT_EQ(bytes.size(), 24u);
  const std::optional<ChartSet> back = read_back(bytes, &arena);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->size(), 0u);
  EXPECT_TRUE(back->log_spectrum.empty() && back->rigid.empty() && back->d2.empty());
}

TEST(ChartSetRecord, ARecordCutShortIsRefusedAtEveryLength) {
  std::mt19937 rng(12);
  std::pmr::monotonic_buffer_resource arena;
  ChartSet set = random_set(rng, true);
  while (set.disks.empty()) set = random_set(rng, true);
  const std::string bytes = bytes_of(set);
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    ChartSet back = placed_in(ChartSet{}, &arena);
    RecordReader reader(bytes.data(), n);
    EXPECT_FALSE(reader.get_chart_set(back)) << n << " of " << bytes.size() << " bytes";
  }
}

TEST(ChartSetRecord, CountsItsBytesCannotHoldAreRefused) {
  std::pmr::monotonic_buffer_resource arena;
  ChartSet one;
  one.disks.resize(1);
  one.minimum_disks = 1;
  const std::string bytes = bytes_of(one);
  ASSERT_TRUE(read_back(bytes, &arena));
  // More minimum disks than disks.
  std::string more_minima = bytes;
  more_minima[0] = 2;
  EXPECT_FALSE(read_back(more_minima, &arena));
  // Four billion disks in a record of one: refused before anything is allocated for them.
  std::string huge = bytes;
  for (int b = 4; b < 8; ++b) huge[std::size_t(b)] = char(0xff);
  EXPECT_FALSE(read_back(huge, &arena));
  // A spectrum longer than the record.
  std::string long_spectrum = bytes;
  long_spectrum[12] = 100;
  EXPECT_FALSE(read_back(long_spectrum, &arena));
}

TEST(ChartSetRecord, AFrameHoldsOnlyWithItsLengthAndCrc) {
  const std::string record = "twelve bytes";
  const auto frame = frame_of(record);
  std::string file(frame.begin(), frame.end());
  file += record;
  std::uint32_t length = 0;
  const char* at = framed_record(file.data(), 0, file.size(), length);
  ASSERT_NE(at, nullptr);
  EXPECT_EQ(std::string(at, length), record);
  EXPECT_EQ(framed_record(file.data(), 0, file.size() - 1, length), nullptr) << "past the end";
  EXPECT_EQ(framed_record(file.data(), 0, kFrameBytes - 1, length), nullptr) << "no whole frame";
  EXPECT_EQ(framed_record(file.data(), 4, 2, length), nullptr) << "an end before the start";
  std::string flipped = file;
  flipped.back() ^= 1;
  EXPECT_EQ(framed_record(flipped.data(), 0, flipped.size(), length), nullptr) << "CRC-32";
}

}  // namespace
}  // namespace reebdex
