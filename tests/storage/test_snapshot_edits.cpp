// Copy-on-write snapshot edits: models stay in id order with labels and charts alongside,
// a replaced model keeps its position, the edited snapshot's input is left as it was (readers
// may hold it), and an index edit shares every other collection's CollectionSnapshot.
#include <gtest/gtest.h>

#include "storage/snapshot_edits.h"
#include "support/tagged_chart_set.h"

namespace reebdex {
namespace {

using testing::tagged;

std::shared_ptr<const CollectionSnapshot> empty_collection(const std::string& name) {
  auto c = std::make_shared<CollectionSnapshot>();
  c->name = name;
  return c;
}

TEST(SnapshotEdits, ModelsStayInIdOrderWithTheirLabelsAndCharts) {
  auto c = empty_collection("c");
  c = collection_with_model(*c, "b", "label b", tagged(2));
  c = collection_with_model(*c, "a", "label a", tagged(1));
  c = collection_with_model(*c, "c", "label c", tagged(3));
  EXPECT_EQ(c->models.ids(), (std::vector<std::string>{"a", "b", "c"}));
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(c->models.label(i), "label " + c->models.id(i));
  ASSERT_EQ(c->models.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(c->models.charts(std::size_t(i)).disks[0].chart_id, i + 1);
  EXPECT_EQ(c->name, "c");
}

TEST(SnapshotEdits, ReplacingKeepsThePositionAndLeavesTheInputAlone) {
  auto before = empty_collection("c");
  before = collection_with_model(*before, "a", "old a", tagged(1));
  before = collection_with_model(*before, "b", "old b", tagged(2));
  auto after = collection_with_model(*before, "a", "new a", tagged(9));
  EXPECT_EQ(after->models.ids(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(after->models.label(0), "new a");
  EXPECT_EQ(after->models.charts(0).disks[0].chart_id, 9);
  EXPECT_EQ(before->models.label(0), "old a");
  EXPECT_EQ(before->models.charts(0).disks[0].chart_id, 1);
}

TEST(SnapshotEdits, RemovingAModel) {
  auto c = empty_collection("c");
  for (const char* id : {"a", "b", "c"}) c = collection_with_model(*c, id, id, tagged(id[0]));
  auto without_b = collection_without_model(*c, "b");
  EXPECT_EQ(without_b->models.ids(), (std::vector<std::string>{"a", "c"}));
  EXPECT_EQ(without_b->models.charts(1).disks[0].chart_id, 'c');
  EXPECT_EQ(c->models.size(), 3u);
  auto unchanged = collection_without_model(*c, "zzz");
  EXPECT_EQ(unchanged->models.ids(), c->models.ids());
}

TEST(SnapshotEdits, IndexEditsShareTheOtherCollections) {
  IndexSnapshot empty;
  auto s = index_with_collection(empty, empty_collection("m"));
  s = index_with_collection(*s, empty_collection("a"));
  s = index_with_collection(*s, empty_collection("z"));
  ASSERT_EQ(s->collections.size(), 3u);
  EXPECT_EQ(s->collections[0]->name, "a");
  EXPECT_EQ(s->collections[2]->name, "z");

  auto changed_m = collection_with_model(*s->find("m"), "id", "", tagged(1));
  auto after = index_with_collection(*s, changed_m);
  ASSERT_EQ(after->collections.size(), 3u);
  EXPECT_EQ(after->find("a"), s->find("a"));  // the same object, not a copy
  EXPECT_EQ(after->find("z"), s->find("z"));
  EXPECT_EQ(after->find("m"), changed_m);
  EXPECT_TRUE(s->find("m")->models.size() == 0);

  auto without_a = index_without_collection(*after, "a");
  ASSERT_EQ(without_a->collections.size(), 2u);
  EXPECT_EQ(without_a->find("a"), nullptr);
  EXPECT_EQ(without_a->find("z"), after->find("z"));
  EXPECT_EQ(after->collections.size(), 3u);
}

TEST(SnapshotEdits, FindIsExact) {
  IndexSnapshot empty;
  auto s = index_with_collection(empty, empty_collection("ab"));
  EXPECT_EQ(s->find("a"), nullptr);
  EXPECT_EQ(s->find("abc"), nullptr);
  EXPECT_NE(s->find("ab"), nullptr);
  EXPECT_EQ(empty.find("ab"), nullptr);
}

}  // namespace
}  // namespace reebdex
