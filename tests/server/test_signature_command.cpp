// `reebdex signature` as a user runs it: the real executable on a real mesh, its JSON fields, the
// segmentation file, and a JSON error with a non-zero exit for a broken file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/command_run.h"

namespace {

using reebdex::testing::CommandRun;

CommandRun run(const std::string& arguments) {
  return reebdex::testing::run_reebdex(arguments);
}

const std::string kMesh = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/horse0.off";

TEST(SignatureCommand, JsonHasEveryDocumentedField) {
  const CommandRun r = run("signature --json " + kMesh);
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"vertices", "faces", "genus", "repairs", "feature_points", "reeb_graph",
                          "charts", "timings_ms", "signature_version"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["vertices"], 5000);
  EXPECT_EQ(j["genus"], 0);
  ASSERT_FALSE(j["feature_points"].empty());
  EXPECT_EQ(j["feature_points"][0]["position"].size(), 3u);
  const auto& graph = j["reeb_graph"];
  EXPECT_EQ(graph["loops"], 0);
  for (const auto& node : graph["nodes"])
    for (const char* key : {"id", "vertex", "f", "kind"}) EXPECT_TRUE(node.contains(key)) << key;
  EXPECT_EQ(graph["arcs"].size(), j["charts"].size());
  double area = 0;
  for (const auto& chart : j["charts"]) {
    EXPECT_TRUE(chart["type"] == "disk" || chart["type"] == "annulus");
    EXPECT_EQ(chart["signature"].size(), 64u);
    EXPECT_EQ(chart["boundary_perimeters"].size(), chart["type"] == "disk" ? 1u : 2u);
    EXPECT_GT(chart["face_count"].get<int>(), 0);
    area += chart["area_ratio"].get<double>();
  }
  EXPECT_NEAR(area, 1.0, 1e-6);
  EXPECT_GT(j["timings_ms"]["total"].get<double>(), 0);
}

TEST(SignatureCommand, SegmentationIsAColouredPly) {
  const std::string out = ::testing::TempDir() + "/horse0-charts.ply";
  std::filesystem::remove(out);
  ASSERT_EQ(run("signature " + kMesh + " --segmentation " + out).exit_code, 0);
  std::ifstream ply(out);
  std::string magic, line;
  std::getline(ply, magic);
  EXPECT_EQ(magic, "ply");
  bool colour = false;
  long faces = 0;
  while (std::getline(ply, line) && line != "end_header") {
    colour = colour || line == "property uchar red";
    if (line.rfind("element face ", 0) == 0) faces = std::stol(line.substr(13));
  }
  EXPECT_TRUE(colour);
  EXPECT_GE(faces, 9996);  // every triangle at least once, split ones more
}

// --render draws the charts as an SVG picture and --plot their λ(ρ), for the charts chosen.
TEST(SignatureCommand, RenderAndPlotWriteSvgFiles) {
  const std::string render = ::testing::TempDir() + "/horse0-charts.svg";
  const std::string plot = ::testing::TempDir() + "/horse0-signatures.svg";
  std::filesystem::remove(render);
  std::filesystem::remove(plot);
  ASSERT_EQ(run("signature " + kMesh + " --render " + render + " --plot " + plot + " --charts 0,2")
                .exit_code,
            0);
  std::ifstream r(render), p(plot);
  std::stringstream picture_stream, curves_stream;
  picture_stream << r.rdbuf();
  curves_stream << p.rdbuf();
  const std::string picture = picture_stream.str(), curves = curves_stream.str();
  EXPECT_EQ(picture.rfind("<svg", 0), 0u);
  EXPECT_GE(int(std::count(picture.begin(), picture.end(), '\n')), 9996);
  EXPECT_NE(picture.find("data-chart=\"0\""), std::string::npos);
  EXPECT_NE(curves.find("chart 0 ("), std::string::npos);
  EXPECT_NE(curves.find("chart 2 ("), std::string::npos);
  EXPECT_EQ(curves.find("chart 1 ("), std::string::npos);
  EXPECT_EQ(run("signature " + kMesh + " --plot " + plot + " --charts 1,x").exit_code, 2);
}

TEST(SignatureCommand, BrokenFileGivesJsonErrorAndExitOne) {
  const std::string path = ::testing::TempDir() + "/broken.off";
  std::ofstream(path) << "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n";
  const CommandRun r = run("signature --json " + path);
  EXPECT_EQ(r.exit_code, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["error"]["code"], "mesh_coordinates_not_finite");
  EXPECT_FALSE(j["error"]["message"].get<std::string>().empty());
}

TEST(SignatureCommand, UsageErrorExitsTwo) {
  EXPECT_EQ(run("signature").exit_code, 2);
}

}  // namespace
