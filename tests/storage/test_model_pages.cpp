// Paged models (storage/model_pages.h), against a plain sorted map as the reference: every
// random sequence of inserts, replacements and deletes keeps ids in order with their labels and
// charts, splits pages before they reach twice their size, drops emptied pages, and shares
// every page but the one changed, which is what makes a write's cost independent of the
// collection's size; the pages' chart counts are always those of their sets. Every page's summary
// has the same rigid pivots, chosen by a load and again by writes while a small collection doubles.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/signatures/panoramic_views.h"
#include "storage/model_pages.h"
#include "support/tagged_chart_set.h"

namespace reebdex {
namespace {

using testing::tagged;

void expect_holds(const ModelPages& pages, const std::map<std::string, int>& reference) {
  ASSERT_EQ(pages.size(), reference.size());
  const ChartSetPages sets = pages.chart_sets();
  ASSERT_EQ(sets.size(), reference.size());
  std::size_t position = 0, disks = 0, annuli = 0;
  for (const auto& [id, tag] : reference) {
    disks += pages.charts(position).disks.size();
    annuli += pages.charts(position).annuli.size();
    EXPECT_EQ(pages.id(position), id);
    EXPECT_EQ(pages.label(position), "label " + std::to_string(tag));
    EXPECT_EQ(pages.charts(position).disks[0].chart_id, tag);
    EXPECT_EQ(&sets[position], &pages.charts(position));  // ranking reads the same sets
    EXPECT_EQ(pages.position_of(id), position);
    ++position;
  }
  EXPECT_EQ(pages.ids().size(), reference.size());
  EXPECT_EQ(pages.disk_count(), disks);
  EXPECT_EQ(pages.annulus_count(), annuli);
}

TEST(ModelPages, RandomEditsMatchASortedMap) {
  std::mt19937 rng(8);
  std::uniform_int_distribution<int> key(0, 3000), action(0, 9);
  ModelPages pages;
  std::map<std::string, int> reference;
  for (int step = 0; step < 6000; ++step) {
    const std::string id = "m" + std::to_string(key(rng));
    if (action(rng) < 7) {  // inserts outnumber deletes: the pages fill and split
      pages = pages.with(id, "label " + std::to_string(step), tagged(step));
      reference[id] = step;
    } else {
      pages = pages.without(id);
      reference.erase(id);
    }
    if (step % 500 == 0) expect_holds(pages, reference);
  }
  expect_holds(pages, reference);
  EXPECT_FALSE(pages.position_of("absent"));
  EXPECT_FALSE(pages.position_of(""));
  EXPECT_FALSE(pages.position_of("m99999"));
  EXPECT_GT(pages.page_count(), 2u);
  EXPECT_LE(pages.page_count(), reference.size() / 2);
}

TEST(ModelPages, AnEditCopiesOnePageAndSharesTheRest) {
  std::vector<std::string> ids, labels;
  std::vector<ChartSet> charts;
  for (int i = 0; i < 10 * int(kModelsPerPage); ++i) {
    char id[16];
    std::snprintf(id, sizeof id, "m%06d", i);
    ids.push_back(id);
    labels.push_back("label " + std::to_string(i));
    charts.push_back(tagged(i));
  }
  const ModelPages before = ModelPages::from_sorted(ids, labels, charts);
  ASSERT_EQ(before.page_count(), 10u);
  const ModelPages after = before.with("m001000x", "label new", tagged(-1));
  ASSERT_EQ(after.size(), before.size() + 1);
  int shared = 0;
  for (std::size_t p = 0; p < before.size(); p += kModelsPerPage) {
    const std::size_t q = p < 1000 ? p : p + 1;  // after the insertion, positions shift by one
    shared += &before.charts(p) == &after.charts(q);
  }
  EXPECT_EQ(shared, 9);  // every page but the one written
  // The old value is untouched for the readers that still hold it.
  EXPECT_EQ(before.size(), ids.size());
  EXPECT_FALSE(before.position_of("m001000x"));
  EXPECT_EQ(after.label(*after.position_of("m001000x")), "label new");
}

TEST(ModelPages, APageSplitsBeforeTwiceItsSizeAndAnEmptiedPageGoes) {
  ModelPages pages;
  for (std::size_t i = 0; i < 2 * kModelsPerPage; ++i)
    pages = pages.with("m" + std::to_string(1000 + i), "", tagged(int(i)));
  EXPECT_EQ(pages.page_count(), 2u);  // split at 2 x kModelsPerPage
  while (pages.size() > 0) pages = pages.without(pages.id(0));
  EXPECT_EQ(pages.page_count(), 0u);
  EXPECT_EQ(pages.chart_sets().size(), 0u);
  pages = pages.with("again", "", tagged(1));
  EXPECT_EQ(pages.position_of("again"), 0u);
}

// A set tagged `tag` with views of their real size, every coefficient `tag` (distinct tags,
// distinct views).
ChartSet with_views(int tag) {
  ChartSet s = tagged(tag);
  s.rigid.assign(panorama_size(), float(tag));
  return s;
}

// The pivots of the pages' summaries, checked to be one set for every page.
const RigidPivots* shared_pivots(const ModelPages& pages) {
  const RigidPivots* pivots = pages.pages().front()->summary.pivots();
  for (const auto& page : pages.pages()) EXPECT_EQ(page->summary.pivots(), pivots);
  return pivots;
}

TEST(ModelPages, PivotsAreChosenByALoadAndByWritesWhileTheCollectionIsSmall) {
  std::vector<std::string> ids, labels;
  std::vector<ChartSet> charts;
  for (int i = 0; i < 1000; ++i) {
    ids.push_back("m" + std::to_string(10000 + i));
    labels.push_back("");
    charts.push_back(with_views(i % 40));
  }
  const ModelPages loaded = ModelPages::from_sorted(ids, labels, charts);
  const RigidPivots* chosen = shared_pivots(loaded);
  ASSERT_NE(chosen, nullptr);
  EXPECT_EQ(chosen->size(), kSummaryPivots);  // 40 distinct views
  // A write that does not double the collection keeps them.
  EXPECT_EQ(shared_pivots(loaded.with("m0", "", with_views(3))), chosen);
  EXPECT_EQ(shared_pivots(loaded.without("m10000")), chosen);

  // From empty, written one at a time: chosen at 1, 2, 4, ... models, so that a collection
  // filled by writes gets pivots from more than its first model.
  ModelPages grown;
  int chosen_again = 0;
  for (int i = 0; i < 300; ++i) {
    const ModelPages before = grown;  // keeps its pivots alive: a new choice has a new address
    grown = before.with("g" + std::to_string(1000 + i), "", with_views(i));
    chosen_again += i == 0 || shared_pivots(grown) != shared_pivots(before);
  }
  EXPECT_EQ(chosen_again, 9) << "chosen at 1, 2, 4, ..., 256 models";
  EXPECT_EQ(shared_pivots(grown)->size(), kSummaryPivots);
}

}  // namespace
}  // namespace reebdex
