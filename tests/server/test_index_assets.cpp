// `reebdex index` on a folder of asset files: a .gltf whose buffers are .bin files beside it is
// indexed with the buffers embedded (a reindex reads the stored bytes alone, the folder gone), the
// .bin files are not taken for meshes, and a GLB and a Collada file are indexed beside it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "support/command_run.h"

namespace {

namespace fs = std::filesystem;
using reebdex::testing::run_reebdex;
using reebdex::testing::run_reebdex_with_stderr;

class IndexAssets : public ::testing::Test {
 protected:
  void SetUp() override {
    const fs::path formats = fs::path(REEBDEX_SHARED_DIR) / "datasets" / "formats";
    if (!fs::exists(formats / "TestScene.gltf")) GTEST_SKIP() << formats << " is not there";
    dir_ = fs::path(::testing::TempDir()) / ("index-assets-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "assets");
    for (const char* name : {"TestScene.gltf", "TestScene.bin", "Mesh_PrimitiveMode_04.gltf",
                             "Mesh_PrimitiveMode_04.bin", "Duck.glb", "duck.dae"})
      fs::copy_file(formats / name, dir_ / "assets" / name);
    db_ = (dir_ / "index.db").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  std::string db_;
};

TEST_F(IndexAssets, AGltfWithBufferFilesIsIndexedSelfContained) {
  const auto run = run_reebdex_with_stderr("index --db " + db_ + " --collection assets " +
                                           (dir_ / "assets").string());
  // Four meshes (the .bin files are buffers), all indexed: the flat square of
  // Mesh_PrimitiveMode_04 is open and is wrapped, once its buffer was read.
  EXPECT_NE(run.err.find("4 files: 4 indexed"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("mesh_buffer_missing"), std::string::npos) << run.err;
  fs::remove_all(dir_ / "assets");  // the stored bytes must be enough
  const auto reindex = run_reebdex_with_stderr("reindex --db " + db_);
  EXPECT_EQ(reindex.exit_code, 0) << reindex.err;
  const auto search =
      run_reebdex("search --db " + db_ + " --collection assets -k 1 --json " +
                  std::string(REEBDEX_SHARED_DIR) + "/datasets/formats/TestScene.gltf");
  ASSERT_EQ(search.exit_code, 0);
  EXPECT_NE(search.out.find("TestScene.gltf"), std::string::npos) << search.out;
}

}  // namespace
