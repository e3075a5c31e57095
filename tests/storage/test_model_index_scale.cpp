// ModelIndex at scale, with the numbers printed (not asserted: they depend on the disk):
// put_model of TOSCA-sized meshes (median of 100, synchronous=FULL), open() with 1,000 models,
// the snapshot's memory per model with 10,000 models (RSS and a count of what it holds), and a
// write's copy-on-write cost in a collection of 10,000. What is asserted is that every model
// loads. Copies are made with raw SQL from one model written through the index, so the rows
// are exactly what put_model writes.
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "storage/mesh_compression.h"
#include "storage/model_check_table.h"
#include "storage/model_index.h"
#include "support/raw_sql.h"

namespace reebdex {
namespace {

namespace fs = std::filesystem;
using testing::sql_run;
using Clock = std::chrono::steady_clock;

const std::string kTosca = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
}

std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * std::size_t(sysconf(_SC_PAGESIZE));
}

class ModelIndexScale : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::ifstream in(kTosca + "/cat0.off", std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    bytes_ = new std::string(bytes.str());
    auto analysis = analyse_mesh_bytes(*bytes_, MeshFormat::off);
    ASSERT_TRUE(analysis) << analysis.error().message;
    analysis_ = new MeshAnalysis(std::move(*analysis));
  }
  static void TearDownTestSuite() {
    delete bytes_;
    delete analysis_;
  }
  void SetUp() override {
    path_ = ::testing::TempDir() + "reebdex_scale_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db";
    remove_files();
  }
  void TearDown() override { remove_files(); }
  void remove_files() {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path_ + suffix);
  }
  static ModelToStore model(const std::string& id) {
    return {id, "cat", *bytes_, MeshFormat::off, analysis_};
  }

  // One model written by the index, then `copies` - 1 more rows like it by SQL, all in
  // collection "c". Without the mesh the file stays small where only the snapshot matters.
  void make_index(int copies, bool with_mesh) {
    {
      auto index = ModelIndex::open(path_);
      ASSERT_TRUE(index) << index.error().message;
      ASSERT_TRUE((*index)->create_collection("c"));
      ASSERT_TRUE((*index)->put_model("c", model("copy00000"), false));
    }
    const std::string mesh = with_mesh ? "mesh" : "x''";
    sql_run(path_,
            "BEGIN;"
            "WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n WHERE i < " +
                std::to_string(copies - 1) +
                ") INSERT INTO models (collection_id, external_id, label, vertices, faces, genus, "
                "surface_area, content_hash, signature_version, mesh_format, mesh_size, "
                "created_at, mesh) SELECT m.collection_id, printf('copy%05d', n.i), m.label, "
                "m.vertices, m.faces, m.genus, m.surface_area, m.content_hash, "
                "m.signature_version, m.mesh_format, m.mesh_size, m.created_at, " +
                mesh +
                " FROM models m, n WHERE m.id = 1;"
                "INSERT INTO charts SELECT m.id, c.chart_index, c.chart_id, c.type, c.at_minimum, "
                "c.area_ratio, c.f_span_ratio, c.perimeter_short, c.perimeter_long, c.face_count, "
                "c.samples, c.lower_node, c.upper_node FROM models m, charts c "
                "WHERE m.id > 1 AND c.model_id = 1;"
                "INSERT INTO spectra SELECT m.id, s.eigenvalues FROM models m, spectra s "
                "WHERE m.id > 1 AND s.model_id = 1;"
                "COMMIT;");
    // The copies' checksums, as the version-4 migration makes them for rows stored before it.
    Result<SqliteConnection> connection = SqliteConnection::open(path_);
    ASSERT_TRUE(connection);
    ASSERT_TRUE(connection->execute("BEGIN"));
    ASSERT_TRUE(fill_model_checks(*connection));
    ASSERT_TRUE(connection->execute("COMMIT"));
  }

  std::string path_;
  static std::string* bytes_;
  static MeshAnalysis* analysis_;
};

std::string* ModelIndexScale::bytes_ = nullptr;
MeshAnalysis* ModelIndexScale::analysis_ = nullptr;

TEST_F(ModelIndexScale, PutModelOfToscaMeshes) {
  auto index = ModelIndex::open(path_);
  ASSERT_TRUE(index);
  ASSERT_TRUE((*index)->create_collection("c"));
  std::vector<double> put_ms, compress_ms;
  for (int i = 0; i < 100; ++i) {
    char id[16];
    std::snprintf(id, sizeof id, "m%03d", i);
    const auto start = Clock::now();
    ASSERT_TRUE((*index)->put_model("c", model(id), false));
    put_ms.push_back(ms_since(start));
    const auto compress_start = Clock::now();
    ASSERT_TRUE(compress_mesh(*bytes_));
    (void)sha256_hex(*bytes_);
    compress_ms.push_back(ms_since(compress_start));
  }
  EXPECT_EQ((*index)->snapshot()->find("c")->models.size(), 100u);
  std::printf(
      "put_model, cat0.off (%zu bytes, %d vertices, %zu charts), synchronous=FULL: median %.2f ms, "
      "p90 %.2f ms, min %.2f ms; of which compress + SHA-256: median %.2f ms\n",
      bytes_->size(), analysis_->clean.mesh.vertex_count(), analysis_->signature.charts.size(),
      median(put_ms), percentile(put_ms, 0.9), *std::min_element(put_ms.begin(), put_ms.end()),
      median(compress_ms));
}

TEST_F(ModelIndexScale, OpenWithAThousandModels) {
  make_index(1000, true);
  std::vector<double> open_ms;
  for (int run = 0; run < 3; ++run) {
    const auto start = Clock::now();
    auto index = ModelIndex::open(path_);
    open_ms.push_back(ms_since(start));
    ASSERT_TRUE(index) << index.error().message;
    ASSERT_EQ((*index)->snapshot()->find("c")->models.size(), 1000u);
  }
  std::printf(
      "open() with 1,000 models (%zu charts each, file %.1f MB, page cache warm): "
      "%.1f / %.1f / %.1f ms\n",
      analysis_->signature.charts.size(), double(fs::file_size(path_)) / 1e6, open_ms[0],
      open_ms[1], open_ms[2]);
}

TEST_F(ModelIndexScale, SnapshotMemoryPerModel) {
  constexpr int kModels = 10'000;
  make_index(kModels, false);
  malloc_trim(0);
  const std::size_t before = resident_bytes();
  const auto start = Clock::now();
  auto index = ModelIndex::open(path_);
  const double open_ms = ms_since(start);
  ASSERT_TRUE(index) << index.error().message;
  malloc_trim(0);
  const std::size_t after = resident_bytes();
  const auto c = (*index)->snapshot()->find("c");
  ASSERT_EQ(c->models.size(), std::size_t(kModels));

  // What the snapshot holds, counted: the three parallel arrays and each ChartSet's heap.
  std::size_t held = 0;
  for (std::size_t m = 0; m < c->models.size(); ++m) {
    held += sizeof(std::string) * 2 + sizeof(ChartSet);
    held += c->models.id(m).capacity() > 15 ? c->models.id(m).capacity() + 1 : 0;
    held += c->models.label(m).capacity() > 15 ? c->models.label(m).capacity() + 1 : 0;
    held += (c->models.charts(m).disks.capacity() + c->models.charts(m).annuli.capacity()) *
            sizeof(ChartDescriptor);
  }
  std::printf(
      "snapshot of %d models of %zu charts: RSS +%.0f bytes per model, counted %.0f bytes "
      "per model (sizeof(ChartDescriptor) = %zu); open() %.0f ms\n",
      kModels, c->models.charts(0).size(), double(after - before) / kModels, double(held) / kModels,
      sizeof(ChartDescriptor), open_ms);

  // A write into this collection copies its arrays (copy-on-write).
  std::vector<double> put_ms;
  for (int i = 0; i < 10; ++i) {
    const auto put_start = Clock::now();
    ASSERT_TRUE((*index)->put_model("c", model("zz" + std::to_string(i)), false));
    put_ms.push_back(ms_since(put_start));
  }
  std::printf("put_model into a collection of %d models: median %.1f ms\n", kModels,
              median(put_ms));
}

}  // namespace
}  // namespace reebdex
