// When the ranking asks the block bound of the models it matches at once: of every model until a
// batch shows it sparing fewer than one in four, then of a sample of about one in eight spread by
// a hash (not by a stride, which an interleaved fill would alias), and of every model again as
// soon as a thread's sample or the next batch shows it sparing more.
#include <gtest/gtest.h>

#include <vector>

#include "core/matching/block_bound_yield.h"

namespace reebdex {
namespace {

std::size_t asked_of(const BlockBoundYield::Part& part, int from, int count) {
  std::size_t asked = 0;
  for (int p = from; p < from + count; ++p) asked += part.asks(p);
  return asked;
}

TEST(BlockBoundYield, AsksEveryModelUntilABatchShowsItSparingFew) {
  BlockBoundYield yield;
  EXPECT_EQ(asked_of(yield.part(), 0, 1000), 1000u);
  yield.record(2048, 600);  // spares more than one in four: worth it
  EXPECT_EQ(asked_of(yield.part(), 0, 1000), 1000u);
  yield.record(2048, 3);  // a cluster of near copies
  const std::size_t sampled = asked_of(yield.part(), 0, 80000);
  EXPECT_GT(sampled, 80000u / 8 * 9 / 10);
  EXPECT_LT(sampled, 80000u / 8 * 11 / 10);
  yield.record(256, 200);  // the next batch sees it sparing again
  EXPECT_EQ(asked_of(yield.part(), 0, 1000), 1000u);
}

TEST(BlockBoundYield, ABatchTooSmallToTellChangesNothing) {
  BlockBoundYield yield;
  yield.record(BlockBoundYield::kJudgedFrom - 1, 0);
  EXPECT_FALSE(yield.sampling());
  yield.record(BlockBoundYield::kJudgedFrom, 0);
  EXPECT_TRUE(yield.sampling());
  yield.record(BlockBoundYield::kJudgedFrom - 1, BlockBoundYield::kJudgedFrom - 1);
  EXPECT_TRUE(yield.sampling());
}

TEST(BlockBoundYield, AThreadWhoseSampleSeesItSparingAsksEveryModelAgain) {
  BlockBoundYield yield;
  yield.record(4096, 0);
  BlockBoundYield::Part part = yield.part();
  for (int i = 0; i < 6; ++i) part.saw(false);
  part.saw(true);
  part.saw(true);  // 2 of 8 spared: one in four
  EXPECT_FALSE(part.sampling());
  EXPECT_EQ(asked_of(part, 0, 1000), 1000u);
  // Another thread's part of the same batch starts from the batch's verdict.
  EXPECT_TRUE(yield.part().sampling());
}

TEST(BlockBoundYield, SeveralSparesOutOfManySamplesKeepSampling) {
  BlockBoundYield yield;
  yield.record(4096, 0);
  BlockBoundYield::Part part = yield.part();
  for (int i = 0; i < 100; ++i) part.saw(i % 10 == 0);  // one in ten
  EXPECT_TRUE(part.sampling());
}

// Sources copied in turn, as the HTTP benchmark's fill copies its 19: every source is sampled
// about as often. A stride of 8 over 2, 4, 8 or 16 interleaved sources would sample one of them
// only.
TEST(BlockBoundYield, TheSampleIsSpreadOverInterleavedSources) {
  for (int sources : {2, 4, 8, 16, 19}) {
    std::vector<std::size_t> per_source(static_cast<std::size_t>(sources), 0);
    for (int p = 0; p < 200000; ++p)
      per_source[std::size_t(p % sources)] += BlockBoundYield::sampled(p);
    const double expected = 200000.0 / sources / 8;
    for (std::size_t count : per_source) {
      EXPECT_GT(double(count), expected * 0.8) << sources << " sources";
      EXPECT_LT(double(count), expected * 1.2) << sources << " sources";
    }
  }
}

}  // namespace
}  // namespace reebdex
