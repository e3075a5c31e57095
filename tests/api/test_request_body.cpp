// How an upload's mesh format is chosen (api/request_body.h); the body limits themselves are
// exercised over HTTP in test_routes and test_http_api.
#include <gtest/gtest.h>

#include "api/request_body.h"

namespace {

using reebdex::choose_mesh_format;
using reebdex::mesh_format_from_content_type;
using reebdex::MeshFormat;

TEST(RequestBody, ContentTypes) {
  EXPECT_EQ(mesh_format_from_content_type("model/stl"), MeshFormat::stl);
  EXPECT_EQ(mesh_format_from_content_type("application/sla"), MeshFormat::stl);
  EXPECT_EQ(mesh_format_from_content_type("Model/OBJ; charset=utf-8"), MeshFormat::obj);
  EXPECT_EQ(mesh_format_from_content_type("application/ply"), MeshFormat::ply);
  EXPECT_EQ(mesh_format_from_content_type("model/x-off"), MeshFormat::off);
  EXPECT_EQ(mesh_format_from_content_type("application/octet-stream"), MeshFormat::unknown);
  EXPECT_EQ(mesh_format_from_content_type("application/x-www-form-urlencoded"),
            MeshFormat::unknown);
  EXPECT_EQ(mesh_format_from_content_type(""), MeshFormat::unknown);
}

TEST(RequestBody, FormatPrecedence) {
  const std::string off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  // An explicit name wins over everything.
  EXPECT_EQ(choose_mesh_format("stl", "x.obj", "model/obj", off).value(), MeshFormat::stl);
  // Then the file name, then the Content-Type, then the content.
  EXPECT_EQ(choose_mesh_format("", "x.PLY", "model/obj", off).value(), MeshFormat::ply);
  EXPECT_EQ(choose_mesh_format("", "x.bin", "model/obj", off).value(), MeshFormat::obj);
  EXPECT_EQ(choose_mesh_format("", "", "application/octet-stream", off).value(), MeshFormat::off);
}

TEST(RequestBody, FormatErrors) {
  EXPECT_EQ(choose_mesh_format("dxf", "", "", "OFF\n").error().code, "mesh_format_unknown");
  EXPECT_EQ(choose_mesh_format("", "", "", "\x01\x02\x03").error().code, "mesh_format_unknown");
  EXPECT_EQ(choose_mesh_format("", "", "", "").error().code, "mesh_missing");
}

}  // namespace
