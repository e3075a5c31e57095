// No reader opens a file a glTF or GLB names: a buffer uri naming a file that exists
// and holds a valid buffer is refused before any library, whatever its spelling, and Assimp
// itself cannot open it either (its file system opens nothing). JSON our parser cannot read as
// Assimp's would (invalid UTF-8, duplicate keys, comments) is refused, never passed on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/reading/asset_import.h"
#include "core/reading/mesh_reader.h"
#include "support/hostile_gltf.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

class GltfExternalReferences : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("reebdex-gltf-refs-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    secret_ = (dir_ / "secret.bin").string();
    std::ofstream(secret_, std::ios::binary) << triangle_buffer();  // a read would succeed
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Every spelling of the secret file's name a reader might open.
  std::vector<std::string> spellings() const {
    const std::string relative =
        std::filesystem::relative(secret_, std::filesystem::current_path()).string();
    std::string encoded;
    for (char c : secret_) encoded += c == '/' ? std::string("%2F") : std::string(1, c);
    return {secret_, relative, "file://" + secret_, "file:" + secret_, encoded, "./" + relative};
  }

  std::filesystem::path dir_;
  std::string secret_;
};

TEST_F(GltfExternalReferences, BufferFilesAreRefusedBeforeAnyLibrary) {
  for (const std::string& uri : spellings()) {
    auto gltf = read_mesh(gltf_naming(uri), MeshFormat::gltf);
    ASSERT_FALSE(gltf) << uri;
    EXPECT_EQ(gltf.error().code, "mesh_buffer_missing") << uri;
    auto glb = read_mesh(glb_naming(uri), MeshFormat::glb);
    ASSERT_FALSE(glb) << uri;
    EXPECT_EQ(glb.error().code, "mesh_buffer_missing") << uri << ": " << glb.error().message;
  }
}

// The layer below the checks: Assimp given the bytes directly opens no file either.
TEST_F(GltfExternalReferences, AssimpOpensNoFileEvenUnchecked) {
  for (const std::string& uri : {secret_, "file://" + secret_}) {
    auto gltf = import_asset(gltf_naming(uri), MeshFormat::gltf, 1000, 1000);
    EXPECT_FALSE(gltf) << uri << " was read";
    auto glb = import_asset(glb_naming(uri), MeshFormat::glb, 1000, 1000);
    EXPECT_FALSE(glb) << uri << " was read";
  }
  // The same file embedded reads: the refusals above are the file system's.
  EXPECT_TRUE(import_asset(triangle_gltf().dump(), MeshFormat::gltf, 1000, 1000));
}

TEST_F(GltfExternalReferences, InvalidUtf8IsRefusedNotTakenForNoUri) {
  std::string text = gltf_naming(secret_);
  const std::size_t at = text.find("reebdex tests");
  ASSERT_NE(at, std::string::npos);
  text[at] = '\xff';  // one invalid byte in "generator", far from the uri
  auto soup = read_mesh(text, MeshFormat::gltf);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_parse_error") << soup.error().message;
  std::string embedded = triangle_gltf().dump();
  embedded[embedded.find("reebdex tests")] = '\xc3';  // a truncated two-byte sequence
  auto alone = read_mesh(embedded, MeshFormat::gltf);
  ASSERT_FALSE(alone);
  EXPECT_EQ(alone.error().code, "mesh_parse_error");
}

TEST_F(GltfExternalReferences, DuplicateKeysCommentsAndTrailingBytesAreRefused) {
  std::string text = triangle_gltf().dump();
  const std::size_t uri = text.find("\"uri\":\"data:");
  ASSERT_NE(uri, std::string::npos);
  std::string twice = text;
  twice.insert(uri, "\"uri\":\"" + secret_ + "\",");  // rapidjson finds the first
  std::string commented = text;
  commented.insert(1, "/* a comment */");
  for (const std::string& bad : {twice, commented, text + " {}", text + std::string(1, '\0')}) {
    auto soup = read_mesh(bad, MeshFormat::gltf);
    ASSERT_FALSE(soup);
    EXPECT_EQ(soup.error().code, "mesh_parse_error") << soup.error().message;
  }
  // A byte-order mark is JSON's business: the file reads.
  EXPECT_TRUE(read_mesh("\xEF\xBB\xBF" + text, MeshFormat::gltf));
}

TEST_F(GltfExternalReferences, OnlyPlainDataUrisAreData) {
  const std::string payload =
      "application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAA"
      "AAAAAAAAgD8AAAAA";
  for (const std::string& uri : {"DATA:" + payload, " data:" + payload, "\x10" + payload}) {
    auto soup = read_mesh(gltf_naming(uri), MeshFormat::gltf);
    ASSERT_FALSE(soup);
    EXPECT_EQ(soup.error().code, "mesh_buffer_missing") << soup.error().message;
  }
  for (const std::string& uri :
       {std::string("data:no-comma"), "data:" + std::string(200, 'x') + ";base64,AAAA"}) {
    auto soup = read_mesh(gltf_naming(uri), MeshFormat::gltf);
    ASSERT_FALSE(soup);
    EXPECT_EQ(soup.error().code, "mesh_parse_error") << soup.error().message;
  }
  EXPECT_TRUE(read_mesh(gltf_naming("data:" + payload), MeshFormat::gltf));
}

TEST_F(GltfExternalReferences, ImageAndExtensionUrisAreRefused) {
  json root = triangle_gltf();
  root["images"] = {{{"uri", secret_}}};
  auto image = read_mesh(root.dump(), MeshFormat::gltf);
  ASSERT_FALSE(image);
  EXPECT_EQ(image.error().code, "mesh_external_reference");
  root["images"] = json::array();
  root["extensions"] = {{"EXT_anything", {{"uri", "https://example.com/x"}}}};
  auto extension = read_mesh(root.dump(), MeshFormat::gltf);
  ASSERT_FALSE(extension);
  EXPECT_EQ(extension.error().code, "mesh_external_reference");
}

}  // namespace
}  // namespace reebdex::testing
