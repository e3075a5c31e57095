// The reader's memory limit grows with the input and stops at the former fixed 1.5 GiB.
#include <gtest/gtest.h>

#include "core/reading/reader_memory_limit.h"

namespace reebdex {
namespace {

TEST(ReaderMemoryLimit, RelativeToTheInputAndCapped) {
  EXPECT_EQ(reader_memory_allowance(0), kReaderMemoryBase);
  EXPECT_EQ(reader_memory_allowance(1 << 20),
            kReaderMemoryBase + kReaderMemoryPerInputByte * (1 << 20));
  EXPECT_LT(reader_memory_allowance(163'000), std::size_t(160) << 20);  // a small file, little
  EXPECT_EQ(reader_memory_allowance(std::size_t(1) << 30), kReaderMemoryCap);
  EXPECT_EQ(reader_memory_allowance(~std::size_t(0)), kReaderMemoryCap);
  EXPECT_GT(mapped_bytes_now(), 0u);
}

}  // namespace
}  // namespace reebdex
