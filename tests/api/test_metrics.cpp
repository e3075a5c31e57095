// The Prometheus text of api/metrics.h.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "api/metrics.h"
#include "api/resident_memory.h"
#include "support/process_mappings.h"

namespace {

TEST(Metrics, HistogramBucketsAreCumulative) {
  reebdex::Histogram h({0.1, 1});
  h.observe(0.05);
  h.observe(0.1);
  h.observe(0.5);
  h.observe(7);
  std::string out;
  h.render(out, "x_seconds", "route=\"/a\"");
  EXPECT_EQ(out,
            "x_seconds_bucket{route=\"/a\",le=\"0.1\"} 2\n"
            "x_seconds_bucket{route=\"/a\",le=\"1\"} 3\n"
            "x_seconds_bucket{route=\"/a\",le=\"+Inf\"} 4\n"
            "x_seconds_sum{route=\"/a\"} 7.65\n"
            "x_seconds_count{route=\"/a\"} 4\n");
}

TEST(Metrics, RequestsErrorsSignaturesAndModels) {
  reebdex::Metrics m;
  m.record_request("/v1/collections", 200, 0.002);
  m.record_request("/v1/collections", 200, 0.003);
  m.record_request("unmatched", 404, 0.0001);
  m.record_error("not_found");
  m.record_signature(0.02);
  reebdex::IndexSnapshot snapshot;
  auto c = std::make_shared<reebdex::CollectionSnapshot>();
  c->name = "to\"sca";
  std::vector<reebdex::ChartSet> charts(2);
  charts[0].disks.resize(3);
  c->models = reebdex::ModelPages::from_sorted({"a", "b"}, {"x", "y"}, std::move(charts));
  snapshot.collections.push_back(c);
  const std::string text = m.prometheus(snapshot, true);
  for (const char* line :
       {"# TYPE reebdex_requests_total counter\n",
        "reebdex_requests_total{route=\"/v1/collections\",status=\"200\"} 2\n",
        "reebdex_requests_total{route=\"unmatched\",status=\"404\"} 1\n",
        "# TYPE reebdex_request_duration_seconds histogram\n",
        "reebdex_request_duration_seconds_count{route=\"/v1/collections\"} 2\n",
        "reebdex_errors_total{code=\"not_found\"} 1\n", "reebdex_signature_seconds_count 1\n",
        "reebdex_ready 1\n", "reebdex_collections 1\n",
        "reebdex_models{collection=\"to\\\"sca\"} 2\n",
        "reebdex_charts{collection=\"to\\\"sca\"} 3\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
}

// Counting a collection's charts reads none of its chart sets: those of a load are in a file
// whose pages would all come back into the process at every scrape.
TEST(Metrics, TheChartCountLeavesALoadsChartsOutOfTheProcess) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("reebdex_metrics_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  auto arena = std::make_shared<reebdex::ChartArena>(dir.string());
  std::vector<reebdex::ChartSet> charts(2);
  charts[1].annuli.resize(2);
  reebdex::IndexSnapshot snapshot;
  auto c = std::make_shared<reebdex::CollectionSnapshot>();
  c->name = "placed";
  c->models =
      reebdex::ModelPages::from_sorted({"a", "b"}, {"x", "y"}, std::move(charts), {}, arena);
  snapshot.collections.push_back(c);
  const void* sets = &c->models.charts(0);  // its address, not read
  ASSERT_NE(reebdex::testing::mapping_of(sets).find("(deleted)"), std::string::npos);
  EXPECT_EQ(reebdex::testing::resident_kb_of_mapping(sets), 0);
  const std::string text = reebdex::Metrics().prometheus(snapshot, true);
  EXPECT_NE(text.find("reebdex_charts{collection=\"placed\"} 2\n"), std::string::npos) << text;
  EXPECT_EQ(reebdex::testing::resident_kb_of_mapping(sets), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace

// The resident memory gauge reads this process's real RSS: a 64 MB block, touched, shows.
// The charts file's pages count in the resident memory but are the kernel's to take back: the
// file gauge rises by a file mapped and read (as the charts file is), not by a heap block.
TEST(Metrics, FilePagesAreToldApartFromTheRest) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("reebdex-file-pages-" + std::to_string(::getpid()));
  constexpr std::size_t kBytes = 64u << 20;
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::ftruncate(fd, off_t(kBytes)), 0);
  void* mapped = ::mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ::close(fd);
  std::filesystem::remove(path);
  ASSERT_NE(mapped, MAP_FAILED);
  const std::size_t file_before = reebdex::resident_file_memory_bytes();
  std::vector<char> block(kBytes, 1);
  const std::size_t file_after_heap = reebdex::resident_file_memory_bytes();
  auto* bytes = static_cast<volatile char*>(mapped);
  for (std::size_t at = 0; at < kBytes; at += 4096) bytes[at] = 1;
  const std::size_t file_after_mapping = reebdex::resident_file_memory_bytes();
  ::munmap(mapped, kBytes);
  EXPECT_LT(file_after_heap, file_before + (8u << 20)) << block[block.size() / 2];
  EXPECT_GT(file_after_mapping, file_after_heap + (48u << 20));
  EXPECT_LE(file_after_mapping, reebdex::resident_memory_bytes() + kBytes);
  reebdex::Metrics m;
  EXPECT_NE(
      m.prometheus(reebdex::IndexSnapshot{}, true).find("\nreebdex_resident_file_memory_bytes "),
      std::string::npos);
}

TEST(Metrics, ResidentMemoryFollowsTheProcess) {
  const std::size_t before = reebdex::resident_memory_bytes();
  ASSERT_GT(before, 0u);
  std::vector<char> block(64u << 20, 1);
  const std::size_t after = reebdex::resident_memory_bytes();
  EXPECT_GT(after, before + (48u << 20)) << block[block.size() / 2];
  reebdex::Metrics m;
  EXPECT_NE(m.prometheus(reebdex::IndexSnapshot{}, true).find("\nprocess_resident_memory_bytes "),
            std::string::npos);
}
