#include "support/mesh_encodings.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace reebdex::testing {
namespace {

template <typename T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

void put_point(std::string& out, Vec3 p) {
  put<float>(out, float(p.x));
  put<float>(out, float(p.y));
  put<float>(out, float(p.z));
}

std::string xyz(const char* prefix, Vec3 p) {
  char line[128];
  std::snprintf(line, sizeof line, "%s%.9g %.9g %.9g\n", prefix, p.x, p.y, p.z);
  return line;
}

Vec3 corner(const TriangleMesh& mesh, const Triangle& t, int i) {
  return mesh.positions[std::size_t(t[std::size_t(i)])];
}

std::string ply_header(const TriangleMesh& mesh, const char* format) {
  return std::string("ply\nformat ") + format + " 1.0\nelement vertex " +
         std::to_string(mesh.vertex_count()) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(mesh.triangle_count()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

}  // namespace

std::string obj_text(const TriangleMesh& mesh) {
  std::string out = "# reebdex test mesh\n";
  for (const Vec3& p : mesh.positions) out += xyz("v ", p);
  for (const Triangle& t : mesh.triangles)
    out += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
           std::to_string(t[2] + 1) + "\n";
  return out;
}

std::string ply_ascii(const TriangleMesh& mesh) {
  std::string out = ply_header(mesh, "ascii");
  for (const Vec3& p : mesh.positions) out += xyz("", p);
  for (const Triangle& t : mesh.triangles)
    out += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
           "\n";
  return out;
}

std::string ply_binary(const TriangleMesh& mesh) {
  std::string out = ply_header(mesh, "binary_little_endian");
  for (const Vec3& p : mesh.positions) put_point(out, p);
  for (const Triangle& t : mesh.triangles) {
    put<std::uint8_t>(out, 3);
    for (int i : t) put<std::int32_t>(out, i);
  }
  return out;
}

std::string stl_ascii(const TriangleMesh& mesh) {
  std::string out = "solid reebdex\n";
  for (const Triangle& t : mesh.triangles) {
    out += " facet normal 0 0 0\n  outer loop\n";
    for (int i = 0; i < 3; ++i) out += xyz("   vertex ", corner(mesh, t, i));
    out += "  endloop\n endfacet\n";
  }
  return out + "endsolid reebdex\n";
}

std::string stl_binary(const TriangleMesh& mesh) {
  std::string out(80, ' ');
  out.replace(0, 6, "binary");
  put<std::uint32_t>(out, std::uint32_t(mesh.triangle_count()));
  for (const Triangle& t : mesh.triangles) {
    put_point(out, Vec3{});
    for (int i = 0; i < 3; ++i) put_point(out, corner(mesh, t, i));
    put<std::uint16_t>(out, 0);
  }
  return out;
}

PolygonSoup soup_of(const TriangleMesh& mesh) {
  return polygon_soup(TriangleMesh(mesh));
}

}  // namespace reebdex::testing
