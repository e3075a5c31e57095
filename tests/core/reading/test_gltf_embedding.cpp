// Embedding a .gltf's buffer files is bounded by the files: 200 buffers naming one
// 1 MiB multipart part grew the daemon by 765 MB; each file is now embedded once, a second
// naming refused before anything is loaded.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/reading/gltf_buffers.h"
#include "core/reading/mesh_reader.h"
#include "support/hostile_gltf.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

std::string naming_many_times(const std::string& uri, int times) {
  json root = triangle_gltf();
  root["buffers"] = json::array();
  for (int i = 0; i < times; ++i) root["buffers"].push_back({{"byteLength", 36}, {"uri", uri}});
  return root.dump();
}

TEST(GltfEmbedding, AFileNamedByManyBuffersIsRefusedBeforeItIsLoadedAgain) {
  int loads = 0;
  auto embedded = embed_gltf_buffers(naming_many_times("part.bin", 200),
                                     [&](const std::string&) -> Result<std::string> {
                                       ++loads;
                                       return std::string(1 << 20, 'x');
                                     });
  ASSERT_FALSE(embedded);
  EXPECT_EQ(embedded.error().code, "mesh_expansion_limit");
  EXPECT_EQ(loads, 1);
  // Spelled differently, the same file: percent-encoding is decoded before the comparison.
  loads = 0;
  json root = json::parse(naming_many_times("part.bin", 1));
  root["buffers"].push_back({{"byteLength", 36}, {"uri", "par%74.bin"}});
  EXPECT_FALSE(embed_gltf_buffers(root.dump(), [&](const std::string&) -> Result<std::string> {
    ++loads;
    return triangle_buffer();
  }));
  EXPECT_EQ(loads, 1);
}

TEST(GltfEmbedding, TheFolderLoaderTakesOneSpellingPerFile) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("reebdex-embedding-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "a.bin", std::ios::binary) << triangle_buffer();
  for (const std::string uri : {"./a.bin", "sub//a.bin", "a.bin/."}) {
    std::ofstream(dir / "scene.gltf") << gltf_naming(uri);
    auto soup = read_mesh_file((dir / "scene.gltf").string());
    ASSERT_FALSE(soup) << uri;
    EXPECT_EQ(soup.error().code, "mesh_buffer_missing") << uri;
  }
  std::ofstream(dir / "scene.gltf") << gltf_naming("a.bin");
  EXPECT_TRUE(read_mesh_file((dir / "scene.gltf").string()));
  // An image beside it is dropped, not refused: the stored bytes read alone.
  json root = json::parse(gltf_naming("a.bin"));
  root["images"] = {{{"uri", "texture.png"}}};
  std::ofstream(dir / "scene.gltf") << root.dump();
  EXPECT_TRUE(read_mesh_file((dir / "scene.gltf").string()));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace reebdex::testing
