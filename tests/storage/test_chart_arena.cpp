// Chart sets placed in a file beside the index (storage/chart_arena.h): their memory is a shared
// mapping of an unlinked file in the arena's directory, they read back as the sets they copy
// (also after their pages were released from the process), a directory that cannot take the file
// leaves them on the heap with the reason, nothing is left in the directory, and a small arena
// reserves little and holds no descriptor. An index opened from a file places every loaded page
// in one arena per collection, none of it left in the process after the load nor brought back by
// counting its charts; pages that writes make are on the heap, and a snapshot still held after
// its index is closed keeps its arena.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "storage/chart_arena.h"
#include "support/model_index_fixture.h"
#include "support/process_mappings.h"
#include "support/ranking_fixtures.h"
#include "support/snapshot_equality.h"

namespace reebdex {
namespace {

namespace fs = std::filesystem;
using testing::mapping_bytes_of;
using testing::mapping_of;
using testing::resident_kb_of_arenas_in;
using testing::resident_kb_of_mapping;
using testing::same_set;

// A fresh empty directory for one test.
std::string empty_directory(const std::string& tag) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("reebdex_arena_" + std::to_string(getpid()) + "_" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::size_t open_descriptors() {
  return std::size_t(std::distance(fs::directory_iterator("/proc/self/fd"), {}));
}

std::vector<ChartSet> random_sets(int n) {
  std::mt19937 rng(5);
  std::vector<ChartSet> sets;
  for (int i = 0; i < n; ++i) sets.push_back(random_set(rng, true));
  return sets;
}

TEST(ChartArena, PlacedSetsAreASharedMappingOfAnUnlinkedFileInItsDirectory) {
  const std::string dir = empty_directory("mapped");
  ChartArena arena(dir);
  const std::vector<ChartSet> sets = random_sets(200);
  std::vector<ChartSet> placed;
  for (const ChartSet& s : sets) placed.push_back(placed_in(s, &arena));
  for (std::size_t i = 0; i < sets.size(); ++i) ASSERT_TRUE(same_set(placed[i], sets[i])) << i;
  const ChartSet& some = placed[3];
  ASSERT_FALSE(some.rigid.empty());
  const std::string line = mapping_of(some.rigid.data());
  // Shared (the 's' of "rw-s"), so that its pages are the file's, not anonymous memory.
  EXPECT_NE(line.find(" rw-s "), std::string::npos) << line;
  EXPECT_NE(line.find(dir), std::string::npos) << line;
  EXPECT_NE(line.find("(deleted)"), std::string::npos) << line;
  EXPECT_EQ(some.rigid.get_allocator().resource(), &arena);
  EXPECT_GT(arena.use().file_bytes, 200 * sizeof(float) * panorama_size());
  EXPECT_EQ(arena.use().heap_bytes, 0u);
  EXPECT_EQ(arena.use().heap_reason, "");
  EXPECT_TRUE(fs::is_empty(dir)) << "the file is unlinked as it is made";
}

TEST(ChartArena, ReleasedPagesReadBackAsWritten) {
  ChartArena arena(empty_directory("released"));
  const std::vector<ChartSet> sets = random_sets(300);
  std::vector<ChartSet> placed;
  for (const ChartSet& s : sets) placed.push_back(placed_in(s, &arena));
  arena.release_written();
  for (std::size_t i = 0; i < sets.size(); ++i) EXPECT_TRUE(same_set(placed[i], sets[i])) << i;
}

TEST(ChartArena, AnAllocationLargerThanAChunkGetsOneOfItsOwn) {
  ChartArena arena(empty_directory("large"));
  ChartSet big;
  big.rigid.assign(std::size_t(40) << 20, 0.5f);  // 160 MiB, past the 64 MiB chunks
  big.rigid.back() = 2.0f;
  const ChartSet placed = placed_in(big, &arena);
  EXPECT_TRUE(same_set(placed, big));
  EXPECT_EQ(arena.use().heap_bytes, 0u);
}

// Every collection has an arena: one of a few models must not reserve a whole large chunk on
// disk (or in memory, on a tmpfs), nor keep a descriptor open for as long as it lives.
TEST(ChartArena, ManySmallArenasReserveLittleAndHoldNoDescriptor) {
  const std::string dir = empty_directory("small");
  const std::vector<ChartSet> sets = random_sets(5);
  const std::size_t descriptors = open_descriptors();
  std::vector<std::unique_ptr<ChartArena>> arenas;
  std::vector<ChartSet> placed;  // after the arenas, so that it is destroyed first
  for (int a = 0; a < 40; ++a) {
    arenas.push_back(std::make_unique<ChartArena>(dir));
    for (const ChartSet& s : sets) placed.push_back(placed_in(s, arenas.back().get()));
  }
  EXPECT_EQ(open_descriptors(), descriptors);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    ASSERT_TRUE(same_set(placed[i], sets[i % sets.size()])) << i;
    ASSERT_NE(mapping_of(placed[i].rigid.data()).find("(deleted)"), std::string::npos);
    EXPECT_LE(mapping_bytes_of(placed[i].rigid.data()), std::size_t(64) << 10) << i;
  }
  for (const auto& arena : arenas) EXPECT_EQ(arena->use().heap_bytes, 0u);
}

TEST(ChartArena, ADirectoryThatCannotTakeTheFileLeavesTheSetsOnTheHeapWithTheReason) {
  const std::string missing = empty_directory("gone") + "/not-there";
  ChartArena arena(missing);
  const std::vector<ChartSet> sets = random_sets(50);
  {
    std::vector<ChartSet> placed;
    for (const ChartSet& s : sets) placed.push_back(placed_in(s, &arena));
    for (std::size_t i = 0; i < sets.size(); ++i) EXPECT_TRUE(same_set(placed[i], sets[i])) << i;
    EXPECT_EQ(mapping_of(placed[0].rigid.data()).find("(deleted)"), std::string::npos);
  }  // freed through the heap they came from (the sanitizers' builds check it)
  const ChartArenaUse use = arena.use();
  EXPECT_EQ(use.file_bytes, 0u);
  EXPECT_GT(use.heap_bytes, 0u);
  EXPECT_NE(use.heap_reason.find(missing), std::string::npos) << use.heap_reason;
}

TEST(ChartArena, AnIndexInMemoryHasNone) {
  EXPECT_EQ(chart_arena_beside(":memory:"), nullptr);
  EXPECT_EQ(chart_arena_beside(""), nullptr);
  EXPECT_NE(chart_arena_beside("index.db"), nullptr);
}

using ChartArenaIndex = testing::ModelIndexTest;

// Every page of each collection, and every vector of its sets, from one arena (or none).
void expect_placement(const CollectionSnapshot& c, bool in_arena) {
  const ChartArena* arena = c.models.pages().front()->arena.get();
  EXPECT_EQ(arena != nullptr, in_arena) << c.name;
  for (const auto& page : c.models.pages()) {
    EXPECT_EQ(page->arena.get(), arena);
    std::pmr::memory_resource* expected =
        arena ? static_cast<std::pmr::memory_resource*>(const_cast<ChartArena*>(arena))
              : std::pmr::get_default_resource();
    EXPECT_EQ(page->charts.get_allocator().resource(), expected);
    for (const ChartSet& s : page->charts) {
      EXPECT_EQ(s.disks.get_allocator().resource(), expected);
      EXPECT_EQ(s.rigid.get_allocator().resource(), expected);
    }
  }
}

TEST_F(ChartArenaIndex, ALoadPlacesEachCollectionInAnArenaAndWritesMakeHeapPages) {
  {
    auto index = open_index();
    put_all(*index, "first");
    put_all(*index, "second");
  }
  std::shared_ptr<const IndexSnapshot> from_heap;
  {
    auto on_heap = ModelIndex::open(path_, {.create = false, .charts_on_heap = true});
    ASSERT_TRUE(on_heap) << on_heap.error().message;
    from_heap = (*on_heap)->snapshot();
  }
  for (const auto& c : from_heap->collections) expect_placement(*c, false);
  auto index = open_index();
  const auto loaded = index->snapshot();
  ASSERT_EQ(loaded->collections.size(), 2u);
  for (const auto& c : loaded->collections) expect_placement(*c, true);
  EXPECT_NE(loaded->collections[0]->models.pages().front()->arena,
            loaded->collections[1]->models.pages().front()->arena);
  testing::expect_same_snapshot(*loaded, *from_heap);

  ASSERT_TRUE(index->put_model("first", to_store(sample("cat0"), "cat-again", "cat"), false));
  const auto written = index->snapshot();
  const CollectionSnapshot& first = *written->collections[0];
  ASSERT_EQ(first.models.page_count(), 1u);  // ten models: one page, now a copy on the heap
  EXPECT_EQ(first.models.pages().front()->arena, nullptr);
  EXPECT_TRUE(same_set(
      first.models.charts(*first.models.position_of("cat0")),
      loaded->collections[0]->models.charts(*loaded->collections[0]->models.position_of("cat0"))));
}

// What makes the charts cost no resident memory until ranking reads them: the load writes them,
// then reads them all to summarise the pages, and releases what it touched.
TEST_F(ChartArenaIndex, AfterALoadNoneOfTheArenasPagesAreInTheProcess) {
  {
    auto index = open_index();
    ASSERT_TRUE(index->create_collection("models"));
    for (int copy = 0; copy < 40; ++copy)  // 400 models, about 1.5 MB of chart sets
      for (const testing::Sample& s : samples())
        ASSERT_TRUE(
            index->put_model("models", to_store(s, s.id + std::to_string(copy), s.label), false));
  }
  auto index = open_index();
  const ModelPages& models = index->snapshot()->collections[0]->models;
  ASSERT_EQ(models.size(), 400u);
  const std::string dir = fs::path(path_).parent_path().string();
  EXPECT_EQ(resident_kb_of_arenas_in(dir), 0);
  // Counting the charts (/metrics, a collection's view) reads no chart set.
  const std::size_t disks = models.disk_count(), annuli = models.annulus_count();
  EXPECT_EQ(resident_kb_of_arenas_in(dir), 0);
  const float* views = models.charts(0).rigid.data();
  ASSERT_NE(mapping_of(views).find("(deleted)"), std::string::npos);
  // Reading the first set's header faulted in its page and the kernel's fault-around (16 pages).
  EXPECT_LE(resident_kb_of_arenas_in(dir), 64 + 4);
  float sum = 0;
  for (std::size_t m = 0; m < models.size(); ++m)
    for (float v : models.charts(m).rigid) sum += v;
  EXPECT_GT(sum, 0);
  EXPECT_GT(resident_kb_of_mapping(views), 0) << "reading them maps them in again";
  std::size_t counted_disks = 0, counted_annuli = 0;
  for (std::size_t m = 0; m < models.size(); ++m) {
    counted_disks += models.charts(m).disks.size();
    counted_annuli += models.charts(m).annuli.size();
  }
  EXPECT_EQ(disks, counted_disks);
  EXPECT_EQ(annuli, counted_annuli);
}

TEST_F(ChartArenaIndex, ASnapshotHeldPastItsIndexKeepsItsCharts) {
  {
    auto index = open_index();
    put_all(*index, "models");
  }
  std::shared_ptr<const IndexSnapshot> held;
  std::vector<ChartSet> copies;
  {
    auto index = open_index();
    held = index->snapshot();
    const ModelPages& models = held->collections[0]->models;
    for (std::size_t m = 0; m < models.size(); ++m) copies.push_back(models.charts(m));
  }
  const ModelPages& models = held->collections[0]->models;
  ASSERT_EQ(models.size(), copies.size());
  for (std::size_t m = 0; m < models.size(); ++m)
    EXPECT_TRUE(same_set(models.charts(m), copies[m])) << models.id(m);
}

}  // namespace
}  // namespace reebdex
