// A ModelIndex under concurrent use (real SQLite file, real analyses): readers never see a torn
// snapshot while a writer adds, replaces and deletes, and concurrent writers all land.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "core/pipeline/analysis_chart_set.h"
#include "storage/model_index.h"
#include "support/model_index_fixture.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

using namespace testing;

std::string numbered_id(const char* prefix, int i) {
  char id[32];
  std::snprintf(id, sizeof id, "%s%03d", prefix, i);
  return id;
}

// Labels say which sample a model was written from, so a reader can tell that the label and the
// charts at one position of a snapshot come from the same write.
TEST_F(ModelIndexTest, ReadersNeverSeeATornSnapshot) {
  const std::size_t n = samples().size();
  std::vector<ChartSet> expected;
  for (const Sample& s : samples()) expected.push_back(analysis_chart_set(s.analysis));
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("busy"));
  ASSERT_TRUE(index->create_collection("quiet"));
  ASSERT_TRUE(index->put_model("quiet", to_store(samples()[0], "only", "0"), false));

  std::atomic<bool> done{false};
  std::atomic<int> snapshots_checked{0}, problems{0};
  auto check = [&](const IndexSnapshot& s) {
    for (const auto& c : s.collections) {
      const std::vector<std::string> ids = c->models.ids();
      if (!std::is_sorted(ids.begin(), ids.end())) return false;
      for (std::size_t m = 0; m < c->models.size(); ++m) {
        const std::size_t which = std::stoul(c->models.label(m));
        if (which >= n || c->models.charts(m).size() == 0 ||
            !same_set(c->models.charts(m), expected[which]))
          return false;
      }
    }
    return s.find("quiet") && s.find("quiet")->models.size() == 1;
  };
  auto reader = [&] {
    while (!done.load()) {
      if (!check(*index->snapshot())) ++problems;
      ++snapshots_checked;
    }
  };
  std::vector<std::thread> readers;
  for (int r = 0; r < 2; ++r) readers.emplace_back(reader);
  int writes = 0;
  auto put = [&](int i, std::size_t which, bool replace) {
    return index->put_model(
        "busy", to_store(samples()[which], numbered_id("m", i), std::to_string(which)), replace);
  };
  for (int i = 0; i < 40; ++i, ++writes) ASSERT_TRUE(put(i, std::size_t(i) % n, false));
  // Replaced by another sample, so both the label and the charts change.
  for (int i = 0; i < 20; ++i, ++writes) ASSERT_TRUE(put(i, std::size_t(i + 1) % n, true));
  for (int i = 30; i < 40; ++i, ++writes)
    ASSERT_TRUE(index->delete_model("busy", numbered_id("m", i)));
  done = true;
  for (std::thread& t : readers) t.join();
  EXPECT_EQ(problems.load(), 0);
  EXPECT_GT(snapshots_checked.load(), writes);
  EXPECT_EQ(index->snapshot()->find("busy")->models.size(), 30u);
}

TEST_F(ModelIndexTest, ConcurrentWritersAllLand) {
  auto index = open_index();
  ASSERT_TRUE(index->create_collection("c"));
  std::vector<std::thread> writers;
  std::atomic<int> failures{0};
  for (int w = 0; w < 4; ++w)
    writers.emplace_back([&, w] {
      for (int i = 0; i < 5; ++i) {
        const Sample& s = samples()[std::size_t(w * 5 + i) % samples().size()];
        const std::string id = numbered_id("w", w * 100 + i);
        if (!index->put_model("c", to_store(s, id, s.label), false)) ++failures;
      }
    });
  for (std::thread& t : writers) t.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(index->snapshot()->find("c")->models.size(), 20u);
  const auto before = index->snapshot();
  index.reset();
  index = open_index();
  expect_same_snapshot(*before, *index->snapshot());
}

}  // namespace
}  // namespace reebdex
