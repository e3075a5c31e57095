// The pipeline on real meshes: every mesh of the TOSCA development set and the closed meshes of
// Debian's libcgal-demo give Reeb charts without error and loops == genus; the open and broken
// CGAL meshes get their specific repair or error. A missing data file fails the test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

#include "core/pipeline/mesh_analysis.h"

namespace reebdex {
namespace {

namespace fs = std::filesystem;

const std::string kTosca = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";
const std::string kCgal = REEBDEX_CGAL_MESHES_DIR;

void expect_valid(const MeshAnalysis& a, const std::string& name) {
  const ShapeSignature& s = a.signature;
  EXPECT_EQ(s.reeb_graph.loops(), a.clean.genus) << name;
  EXPECT_FALSE(s.charts.empty()) << name;
  double area = 0;
  for (const ReebChart& c : s.charts) {
    EXPECT_EQ(c.euler_characteristic, c.type == ChartType::disk ? 1 : 0)
        << name << " chart " << c.id;
    area += c.area_ratio;
  }
  EXPECT_NEAR(area, 1.0, 1e-6) << name;
}

std::string character_of(const std::string& file) {
  std::string c = file.substr(0, file.find_first_of("0123456789_."));
  return c == "man" ? "david" : c == "woman" ? "victoria" : c;
}

TEST(RealMeshes, EveryToscaMeshGivesValidCharts) {
  ASSERT_TRUE(fs::is_directory(kTosca)) << kTosca;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kTosca))
    if (entry.path().extension() == ".off") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_EQ(files.size(), 100u);
  struct Counts {
    std::vector<int> features, charts;
  };
  std::map<std::string, Counts> per_class;
  for (const fs::path& file : files) {
    auto a = analyse_mesh_file(file.string());
    ASSERT_TRUE(a.ok()) << file << ": " << a.error().code << " " << a.error().message;
    EXPECT_EQ(a->clean.genus, 0) << file;
    expect_valid(*a, file.filename().string());
    Counts& c = per_class[character_of(file.filename().string())];
    c.features.push_back(int(a->signature.feature_points.vertices.size()));
    c.charts.push_back(int(a->signature.charts.size()));
  }
  auto summary = [](std::vector<int> v) {
    std::sort(v.begin(), v.end());
    return std::to_string(v.front()) + "/" + std::to_string(v[v.size() / 2]) + "/" +
           std::to_string(v.back());
  };
  std::printf("| class | meshes | feature points min/median/max | charts min/median/max |\n");
  for (const auto& [name, c] : per_class)
    std::printf("| %s | %zu | %s | %s |\n", name.c_str(), c.charts.size(),
                summary(c.features).c_str(), summary(c.charts).c_str());
}

TEST(RealMeshes, ToscaHoleIsFilled) {
  auto a = analyse_mesh_file(kTosca + "/victoria10.off");
  ASSERT_TRUE(a.ok()) << a.error().message;
  bool filled = false;
  for (const Repair& r : a->clean.repairs) filled = filled || r.kind == "filled_holes";
  EXPECT_TRUE(filled);
}

struct ClosedCgalMesh {
  const char* file;
  int genus;
};

void PrintTo(const ClosedCgalMesh& m, std::ostream* out) {
  *out << m.file;
}

class CgalClosed : public ::testing::TestWithParam<ClosedCgalMesh> {};

TEST_P(CgalClosed, ChartsWithLoopsEqualToGenus) {
  const auto [file, genus] = GetParam();
  const std::string path = kCgal + "/" + file;
  ASSERT_TRUE(fs::exists(path)) << path << " missing: run scripts/fetch-cgal-meshes";
  auto a = analyse_mesh_file(path);
  ASSERT_TRUE(a.ok()) << file << ": " << a.error().code << " " << a.error().message;
  EXPECT_EQ(a->clean.genus, genus);
  expect_valid(*a, file);
}

INSTANTIATE_TEST_SUITE_P(
    DebianLibcgalDemo, CgalClosed,
    ::testing::Values(ClosedCgalMesh{"armadillo.off", 0}, ClosedCgalMesh{"camel.off", 0},
                      ClosedCgalMesh{"cow.off", 0}, ClosedCgalMesh{"dino.off", 0},
                      ClosedCgalMesh{"hand.off", 0}, ClosedCgalMesh{"man.off", 0},
                      ClosedCgalMesh{"elephant.off", 3}, ClosedCgalMesh{"elk.off", 1},
                      ClosedCgalMesh{"eight.off", 2}),
    [](const auto& info) {
      std::string name = info.param.file;
      return name.substr(0, name.find('.'));
    });

// The open and broken CGAL meshes: each gets its specific repair (and then valid charts) or its
// specific error.
struct BrokenCgalMesh {
  const char* file;
  const char* repair_or_error;  // a repair kind when the mesh is analysed, else an error code
  int genus;
};

void PrintTo(const BrokenCgalMesh& m, std::ostream* out) {
  *out << m.file;
}

class CgalBroken : public ::testing::TestWithParam<BrokenCgalMesh> {};

TEST_P(CgalBroken, GetsItsRepairOrItsError) {
  const auto [file, expected, genus] = GetParam();
  const std::string path = kCgal + "/" + file;
  ASSERT_TRUE(fs::exists(path)) << path << " missing: run scripts/fetch-cgal-meshes";
  AnalysisOptions strict;
  strict.repair = RepairMode::strict;
  auto a = analyse_mesh_file(path, strict);
  if (std::string(expected).rfind("mesh_", 0) == 0) {
    ASSERT_FALSE(a.ok()) << file << " was accepted";
    EXPECT_EQ(a.error().code, expected) << a.error().message;
    EXPECT_FALSE(a.error().message.empty());
    // What strict refuses, the default (auto) wraps and analyses.
    auto wrapped = analyse_mesh_file(path);
    ASSERT_TRUE(wrapped.ok()) << file << ": " << wrapped.error().code << " "
                              << wrapped.error().message;
    EXPECT_TRUE(wrapped->wrap.has_value()) << file << " was not wrapped";
    expect_valid(*wrapped, file);
    return;
  }
  ASSERT_TRUE(a.ok()) << file << ": " << a.error().code << " " << a.error().message;
  bool repaired = false;
  for (const Repair& r : a->clean.repairs) repaired = repaired || r.kind == expected;
  EXPECT_TRUE(repaired) << file << " lacks the repair " << expected;
  EXPECT_EQ(a->clean.genus, genus);
  expect_valid(*a, file);
}

INSTANTIATE_TEST_SUITE_P(DebianLibcgalDemo, CgalBroken,
                         ::testing::Values(BrokenCgalMesh{"lion.off", "filled_holes", 0},
                                           BrokenCgalMesh{"pig.off", "filled_holes", 0},
                                           BrokenCgalMesh{"pig.stl", "mesh_open", 0},
                                           BrokenCgalMesh{"cube-ouvert.off", "filled_holes", 0},
                                           BrokenCgalMesh{"elephant-with-holes.off", "filled_holes",
                                                          3},
                                           BrokenCgalMesh{"blobby_3cc.off", "mesh_open", 0},
                                           BrokenCgalMesh{"degtri_sliding.off", "mesh_open", 0}),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace reebdex
