// The binary snapshot file (storage/snapshot_file.h), measured against SQLite by bench-open:
// real chart sets (with their rigid terms) come back bit for bit in the same pages' order, and a
// flipped byte or a cut file is refused as storage_corrupt instead of read as other charts, and
// so is a file of the format before the rigid terms.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/mesh/mesh_writing.h"
#include "core/pipeline/analysis_chart_set.h"
#include "core/pipeline/mesh_analysis.h"
#include "storage/snapshot_file.h"
#include "support/http_testing.h"
#include "support/shapes.h"
#include "support/snapshot_equality.h"

namespace reebdex::testing {
namespace {

ModelPages real_models() {
  std::vector<std::string> ids, labels;
  std::vector<ChartSet> charts;
  int n = 0;
  for (const TriangleMesh& mesh :
       {shapes::body_with_limbs(4, 12), shapes::genus_surface(2, 8), shapes::icosphere(3)}) {
    Result<MeshAnalysis> a = analyse_mesh_bytes(off_text(mesh), MeshFormat::off);
    EXPECT_TRUE(a) << a.error().message;
    for (SampleScale scale : {SampleScale::log, SampleScale::linear}) {
      ids.push_back("m" + std::to_string(n++));
      labels.push_back(n % 2 ? "label é" : "");
      charts.push_back(analysis_chart_set(*a, scale));
    }
  }
  return ModelPages::from_sorted(std::move(ids), std::move(labels), std::move(charts));
}

TEST(SnapshotFile, ChartSetsComeBackBitForBitAndDamageIsRefused) {
  TempDir dir;
  const std::string path = dir.file("snapshot.bin");
  const ModelPages models = real_models();
  auto written = write_snapshot_file(models, path);
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(*written, std::filesystem::file_size(path));
  auto read = read_snapshot_file(path);
  ASSERT_TRUE(read) << read.error().message;
  ASSERT_EQ(read->size(), models.size());
  for (std::size_t m = 0; m < models.size(); ++m) {
    EXPECT_EQ(read->charts(m).rigid.size(), panorama_size()) << models.id(m);
    EXPECT_EQ(read->charts(m).d2.size(), std::size_t(kD2Bins)) << models.id(m);
    EXPECT_EQ(read->id(m), models.id(m));
    EXPECT_EQ(read->label(m), models.label(m));
    EXPECT_TRUE(same_set(read->charts(m), models.charts(m))) << models.id(m);
  }
  std::string bytes = read_file(path);
  for (std::size_t at : {std::size_t(3), std::size_t(9), bytes.size() / 2, bytes.size() - 1}) {
    std::string damaged = bytes;
    damaged[at] = char(damaged[at] ^ 0x10);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << damaged;
    EXPECT_EQ(read_snapshot_file(path).error().code, "storage_corrupt") << "byte " << at;
  }
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 7);
  EXPECT_EQ(read_snapshot_file(path).error().code, "storage_corrupt");
}

// A file of the format before the rigid terms (records only, no header) is refused whole, to be
// written again, never read as other charts.
TEST(SnapshotFile, AFileOfTheFormerFormatIsRefused) {
  TempDir dir;
  const std::string path = dir.file("snapshot.bin");
  ASSERT_TRUE(write_snapshot_file(real_models(), path));
  const std::string records = read_file(path).substr(12);  // the 8-byte mark and the format
  std::ofstream(path, std::ios::binary | std::ios::trunc) << records;
  auto read = read_snapshot_file(path);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().code, "storage_corrupt");
  EXPECT_NE(read.error().message.find("format 3"), std::string::npos) << read.error().message;
  // Format 2 kept the samples as floats: its records would be misread.
  ASSERT_TRUE(write_snapshot_file(real_models(), path));
  std::string former = read_file(path);
  const std::uint32_t two = 2;
  former.replace(8, sizeof two, reinterpret_cast<const char*>(&two), sizeof two);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << former;
  read = read_snapshot_file(path);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().code, "storage_corrupt");
}

}  // namespace
}  // namespace reebdex::testing
