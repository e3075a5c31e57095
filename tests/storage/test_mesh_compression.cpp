// Stored meshes: zlib round trips (empty, text, incompressible bytes) give the very bytes back;
// a wrong recorded size, damaged data or a size past 1 GiB read as "storage_corrupt"; a mesh
// past 1 GiB is refused as "mesh_too_large" before any memory is spent on it.
#include <gtest/gtest.h>
#include <sys/mman.h>

#include <random>

#include "storage/mesh_compression.h"

namespace reebdex {
namespace {

std::string random_bytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng() & 0xff);
  return s;
}

std::string off_like_text() {
  std::string s = "OFF\n1000 0 0\n";
  for (int i = 0; i < 1000; ++i) s += std::to_string(i * 0.001) + " 0.5 -0.25\n";
  return s;
}

void expect_round_trip(const std::string& bytes) {
  Result<std::string> compressed = compress_mesh(bytes);
  ASSERT_TRUE(compressed) << compressed.error().message;
  Result<std::string> back = decompress_mesh(*compressed, std::int64_t(bytes.size()));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(*back, bytes);
}

TEST(MeshCompression, RoundTripsExactly) {
  expect_round_trip("");
  expect_round_trip(off_like_text());
  expect_round_trip(random_bytes(100'000, 1));
  expect_round_trip(std::string("\0\0\x01\xff", 4));
}

TEST(MeshCompression, TextShrinks) {
  const std::string text = off_like_text();
  Result<std::string> compressed = compress_mesh(text);
  ASSERT_TRUE(compressed);
  EXPECT_LT(compressed->size(), text.size() / 2);
}

TEST(MeshCompression, WrongRecordedSizeIsCorrupt) {
  const std::string text = off_like_text();
  Result<std::string> compressed = compress_mesh(text);
  ASSERT_TRUE(compressed);
  for (std::int64_t size : {std::int64_t(text.size()) - 1, std::int64_t(text.size()) + 1,
                            std::int64_t(0), std::int64_t(-1)}) {
    Result<std::string> back = decompress_mesh(*compressed, size);
    ASSERT_FALSE(back) << size;
    EXPECT_EQ(back.error().code, "storage_corrupt") << size;
  }
}

TEST(MeshCompression, DamagedDataIsCorrupt) {
  const std::string text = off_like_text();
  Result<std::string> compressed = compress_mesh(text);
  ASSERT_TRUE(compressed);
  std::string truncated = compressed->substr(0, compressed->size() / 2);
  EXPECT_EQ(decompress_mesh(truncated, std::int64_t(text.size())).error().code, "storage_corrupt");
  std::string flipped = *compressed;
  flipped[flipped.size() / 2] ^= 0x55;
  EXPECT_FALSE(decompress_mesh(flipped, std::int64_t(text.size())));
  EXPECT_EQ(decompress_mesh("not zlib at all", 100).error().code, "storage_corrupt");
}

TEST(MeshCompression, SizesPastOneGibibyteAreCorruptWhenRead) {
  Result<std::string> back = decompress_mesh("x", kMaxStoredMeshBytes + 1);
  ASSERT_FALSE(back);
  EXPECT_EQ(back.error().code, "storage_corrupt");
}

TEST(MeshCompression, MeshesPastOneGibibyteAreRefused) {
  // Reserved address space that is never touched: the refusal must come before any read.
  const std::size_t size = std::size_t(kMaxStoredMeshBytes) + 1;
  void* region = mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  ASSERT_NE(region, MAP_FAILED);
  Result<std::string> compressed =
      compress_mesh(std::string_view(static_cast<char*>(region), size));
  munmap(region, size);
  ASSERT_FALSE(compressed);
  EXPECT_EQ(compressed.error().code, "mesh_too_large");
}

}  // namespace
}  // namespace reebdex
