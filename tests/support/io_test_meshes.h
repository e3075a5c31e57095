// Small meshes with known answers and the means to write them in every format, shared by the
// mesh reader and cleaning tests. Header-only: each test_*.cpp is its own executable.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/mesh.h"
#include "core/reading/mesh_reader.h"

namespace reebdex::io_test {

struct SampleMesh {
  std::vector<Vec3> positions;
  std::vector<std::vector<std::int64_t>> faces;  // counter-clockwise seen from outside
};

inline SampleMesh tetrahedron() {
  return {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
          {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

// Unit cube with six quads.
inline SampleMesh cube() {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
          {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}}};
}

inline SampleMesh octahedron() {
  return {{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
          {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}};
}

inline PolygonSoup soup_of(const SampleMesh& mesh) {
  return {mesh.positions, mesh.faces, {}};
}

// (Built with snprintf and +=: GCC 12 warns falsely on chains of std::string operator+.)
inline std::string to_off(const SampleMesh& mesh) {
  char line[128];
  std::snprintf(line, sizeof line, "OFF\n%zu %zu 0\n", mesh.positions.size(), mesh.faces.size());
  std::string out = line;
  for (Vec3 p : mesh.positions) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
    out += line;
  }
  for (const auto& face : mesh.faces) {
    out += std::to_string(face.size());
    for (std::int64_t v : face) {
      out += ' ';
      out += std::to_string(v);
    }
    out += '\n';
  }
  return out;
}

// Appends a scalar in the given byte order.
template <class T>
void put(std::string& out, T value, bool big_endian = false) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big))
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

inline void expect_same_positions(const std::vector<Vec3>& got, const std::vector<Vec3>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_DOUBLE_EQ(got[i].x, want[i].x) << "vertex " << i;
    EXPECT_DOUBLE_EQ(got[i].y, want[i].y) << "vertex " << i;
    EXPECT_DOUBLE_EQ(got[i].z, want[i].z) << "vertex " << i;
  }
}

// Writes bytes to a fresh file under the test temporary directory and returns its path.
inline std::string write_temp_file(const std::string& name, std::string_view bytes) {
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "reebdex_io_tests";
  std::filesystem::create_directories(dir);
  std::filesystem::path path = dir / name;
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

// Expects an error with this code and returns its message (empty on success, which fails).
template <class T>
std::string expect_error(const Result<T>& result, const std::string& code) {
  EXPECT_FALSE(result.ok()) << "expected " << code;
  if (result.ok()) return "";
  EXPECT_EQ(result.error().code, code) << result.error().message;
  return result.error().message;
}

}  // namespace reebdex::io_test
