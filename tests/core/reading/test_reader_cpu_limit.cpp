// The reader's CPU time limit grows with the file: a 3MF of a few kB whose component
// tree lib3mf walks 2^32 times while reading held its reader for the whole former 60 s.
#include <gtest/gtest.h>

#include "core/reading/mesh_reader.h"
#include "core/reading/reader_cpu_limit.h"
#include "support/asset_files.h"

namespace reebdex::testing {
namespace {

TEST(ReaderCpuLimit, GrowsWithTheFileUpToTheCap) {
  EXPECT_EQ(reader_cpu_seconds(0), kReaderCpuBaseSeconds);
  EXPECT_EQ(reader_cpu_seconds(1), kReaderCpuBaseSeconds + 1);
  EXPECT_EQ(reader_cpu_seconds(kReaderBytesPerCpuSecond), kReaderCpuBaseSeconds + 1);
  EXPECT_EQ(reader_cpu_seconds(10 * kReaderBytesPerCpuSecond + 1), kReaderCpuBaseSeconds + 11);
  EXPECT_EQ(reader_cpu_seconds(std::size_t(1) << 40), kReaderCpuCapSeconds);
}

TEST(ReaderCpuLimit, ASmall3mfThatLib3mfWalksWithoutEndStopsAtItsSizesLimit) {
  const std::string package = threemf_component_tree(32);
  ASSERT_LT(package.size(), 8000u);
  auto soup = read_mesh(package, MeshFormat::threemf);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_reader_limit") << soup.error().message;
  // The message names the limit that stopped it: the small file's, not the former minute.
  const std::string limit = std::to_string(reader_cpu_seconds(package.size())) + " s CPU time";
  EXPECT_NE(soup.error().message.find(limit), std::string::npos) << soup.error().message;
}

}  // namespace
}  // namespace reebdex::testing
