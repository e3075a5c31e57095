// The daemon trusts a reader's answer only as far as the file it was given allows: a reader a
// hostile file took over (the sandbox's premise) could otherwise answer 2 million vertices for a
// 1 kB upload, or announce 144 MB that the daemon would read. Here the reader is a stand-in
// (REEBDEX_READER) that answers what a taken-over reader could.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/reading/mesh_reader.h"
#include "support/asset_files.h"

namespace reebdex {
namespace {

template <class T>
void put(std::string& out, T value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

// A geometry answer (asset_reader.cpp's encoding) of `vertices` vertices and one triangle.
std::string geometry_answer(std::uint64_t vertices) {
  std::string answer(1, '\0');
  for (std::uint64_t count : {vertices, std::uint64_t(1), std::uint64_t(0), std::uint64_t(0)})
    put(answer, count);
  for (std::uint64_t v = 0; v < vertices; ++v)
    for (double c : {double(v), double(v % 7), 1.0}) put(answer, c);
  for (std::uint32_t i : {0u, 1u, 2u}) put(answer, i);
  return answer;
}

// A reader that writes `stdout_bytes` whatever it is given.
class StandInReader : public ::testing::Test {
 protected:
  void TearDown() override {
    unsetenv("REEBDEX_READER");
    std::filesystem::remove_all(folder_);
  }

  Result<PolygonSoup> read_with_answer(const std::string& stdout_bytes) {
    std::filesystem::create_directories(folder_);
    std::ofstream(folder_ / "answer", std::ios::binary) << stdout_bytes;
    const auto script = folder_ / "reader";
    std::ofstream(script) << "#!/bin/sh\nexec /bin/cat '" << (folder_ / "answer").string() << "'\n";
    std::filesystem::permissions(script, std::filesystem::perms::owner_all);
    EXPECT_EQ(setenv("REEBDEX_READER", script.c_str(), 1), 0);
    const testing::GltfScene scene{{{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2}, 4}}};
    const std::string gltf = testing::gltf_text(scene);
    EXPECT_LT(gltf.size(), 2000u);
    return read_mesh(gltf, MeshFormat::gltf);
  }

  std::filesystem::path folder_ = std::filesystem::temp_directory_path() /
                                  ("reebdex-stand-in-reader-" + std::to_string(getpid()));
};

TEST_F(StandInReader, TheAnswerStandsInForARealRead) {
  // The stand-in works: an answer within the bounds is the mesh read.
  std::string out;
  const std::string answer = geometry_answer(3);
  put(out, std::uint64_t(answer.size()));
  auto soup = read_with_answer(out + answer);
  ASSERT_TRUE(soup) << soup.error().code << ": " << soup.error().message;
  EXPECT_EQ(soup->positions.size(), 3u);
}

TEST_F(StandInReader, MoreVerticesThanTheFileMayPlaceAreRefused) {
  // 300,000 vertices (7 MB of answer) for a file of under 2 kB: within the caps of 2 million.
  std::string out;
  const std::string answer = geometry_answer(300'000);
  put(out, std::uint64_t(answer.size()));
  auto soup = read_with_answer(out + answer);
  ASSERT_FALSE(soup) << "read " << soup->positions.size() << " vertices";
  EXPECT_EQ(soup.error().code, "mesh_expansion_limit") << soup.error().message;
}

TEST_F(StandInReader, AnAnswerLongerThanTheFileAllowsIsNotRead) {
  // 50 MB announced: under the 144 MB the caps alone allow, over what a small file may place.
  std::string out;
  put(out, std::uint64_t(50) << 20);
  auto soup = read_with_answer(out);
  ASSERT_FALSE(soup);
  EXPECT_EQ(soup.error().code, "mesh_reader_crashed");
  EXPECT_NE(soup.error().message.find("more than the caps allow"), std::string::npos)
      << soup.error().message;
}

}  // namespace
}  // namespace reebdex
