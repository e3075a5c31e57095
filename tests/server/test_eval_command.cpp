// `reebdex eval` as a user runs it on the TOSCA set: every output it promises (tables, JSON,
// distance matrix CSV, precision-recall SVG), failures reported and excluded, not fatal.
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

const std::string kTosca = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k";

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(EvalCommand, JsonMatrixAndPlotForAllMethods) {
  const std::string dir = ::testing::TempDir();
  const std::string matrix = dir + "/matrix.csv", plot = dir + "/pr.svg";
  const CommandRun r =
      run("eval " + kTosca + "/meshes --labels " + kTosca +
          "/labels-kind.csv --method all --json --matrix " + matrix + " --plot " + plot);
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["models"], 100);
  ASSERT_EQ(j["methods"].size(), 7u);
  for (const auto& m : j["methods"]) {
    for (const char* key : {"nn", "first_tier", "second_tier", "e_measure", "dcg"}) {
      const double x = m["scores"][key];
      EXPECT_GE(x, 0);
      EXPECT_LE(x, 1);
    }
    EXPECT_EQ(m["per_class"].size(), 7u);
    EXPECT_EQ(m["precision_recall"].size(), 21u);
  }
  EXPECT_EQ(j["methods"][0]["method"], "fused");
  EXPECT_EQ(j["methods"][1]["method"], "RCU");
  EXPECT_EQ(j["methods"][2]["method"], "spectral");
  EXPECT_EQ(j["methods"][3]["method"], "rigid");
  EXPECT_EQ(j["methods"][6]["method"], "SHD");
  // Ranking auto: the fused row says which rigid weight the set's own term agreement chose; on
  // posed characters the intrinsic terms agree more and the rigid term gets almost nothing.
  const auto& weights = j["methods"][0]["weights"];
  EXPECT_EQ(weights["agreement"]["models"], 100);
  EXPECT_GT(weights["agreement"]["intrinsic"].get<double>(),
            weights["agreement"]["extrinsic"].get<double>());
  EXPECT_LT(weights["rigid_weight"].get<double>(), 0.05);
  // With the kinds, the default ranks every query's class first (README, Quality on TOSCA).
  EXPECT_EQ(j["methods"][0]["scores"]["nn"], 1.0);
  // One entry a model analysed: what was analysed, how long it took, what was repaired.
  ASSERT_EQ(j["analyses"].size(), 100u);
  for (const auto& a : j["analyses"]) {
    // TOSCA meshes (5,000 vertices) are analysed on the exact path: a few vertices split or
    // merged, a few stray pieces dropped, never wrapped or simplified.
    EXPECT_GT(a["vertices"].get<int>(), 4000) << a.dump();
    EXPECT_LE(a["vertices"].get<int>(), 5010) << a.dump();
    EXPECT_GT(a["analysis_ms"].get<double>(), 0);
    ASSERT_TRUE(a["repairs"].is_array());
    EXPECT_EQ(a["spectrum"].size(), 20u) << a["file"];  // the default eigenvalues
    for (const auto& r : a["repairs"]) {
      EXPECT_NE(r["kind"], "wrapped") << a.dump();
      EXPECT_NE(r["kind"], "simplified") << a.dump();
    }
  }
  EXPECT_EQ(j["analyses"][0]["file"], "cat0.off");
  // Pose-invariant charts beat the pose-sensitive global D2 on this articulated set.
  EXPECT_GT(j["methods"][1]["scores"]["first_tier"], j["methods"][5]["scores"]["first_tier"]);

  std::istringstream csv(read_file(matrix));
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("file,label,", 0), 0u);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 101);
  int rows = 0;
  while (std::getline(csv, row)) {
    EXPECT_EQ(std::count(row.begin(), row.end(), ','), 101) << row.substr(0, 40);
    ++rows;
  }
  EXPECT_EQ(rows, 100);

  const std::string svg = read_file(plot);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("RCU"), std::string::npos);
  EXPECT_NE(svg.find("D2"), std::string::npos);
}

TEST(EvalCommand, FailedFilesAreReportedAndExcluded) {
  const std::string dir = ::testing::TempDir() + "/eval-small";
  std::filesystem::create_directories(dir);
  std::ofstream labels(dir + "/labels.csv");
  labels << "file,class\n";
  for (const char* f : {"cat0.off", "cat1.off", "horse0.off", "horse5.off"}) {
    std::filesystem::copy_file(kTosca + "/meshes/" + f, dir + "/" + f,
                               std::filesystem::copy_options::overwrite_existing);
    labels << f << ',' << std::string(f).substr(0, std::string(f).find_first_of("0123456789"))
           << '\n';
  }
  std::ofstream(dir + "/broken.off") << "OFF\n3 1 0\n0 0 0\n";
  labels << "broken.off,cat\nmissing.off,horse\n";
  labels.close();
  const CommandRun r = run("eval " + dir + " --labels " + dir + "/labels.csv --json");
  ASSERT_EQ(r.exit_code, 0);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["models"], 4);
  ASSERT_EQ(j["failures"].size(), 2u);
  EXPECT_NE(j["failures"][0].get<std::string>().find("broken.off: mesh_truncated"),
            std::string::npos);
  EXPECT_NE(j["failures"][1].get<std::string>().find("missing.off: io_error"), std::string::npos);
}

// A label that is not UTF-8 (as a labels file written in Latin-1 has it) once aborted eval --json
// (nlohmann's type_error.316): it is written with U+FFFD in place of the bad byte.
TEST(EvalCommand, JsonWithALabelThatIsNotUtf8) {
  const std::string labels = ::testing::TempDir() + "/latin1-labels.csv";
  std::ofstream(labels) << "file,class\ncat0.off,ch\xe9vre\ncat1.off,ch\xe9vre\n";
  const CommandRun r =
      run("eval " + kTosca + "/meshes --labels " + labels + " --method rcu --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_EQ(j["analyses"][0]["label"], "ch\xef\xbf\xbdvre");
}

// A file name that is not UTF-8 aborted eval --json the same way: its bytes too are replaced.
TEST(EvalCommand, JsonWithAFileNameThatIsNotUtf8) {
  const std::string dir = ::testing::TempDir() + "/latin1-names";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kTosca + "/meshes/cat0.off", dir + "/ch\xe9vre0.off");
  std::filesystem::copy_file(kTosca + "/meshes/cat1.off", dir + "/cat1.off");
  std::ofstream(dir + "/labels.csv") << "file,class\nch\xe9vre0.off,cat\ncat1.off,cat\n";
  const CommandRun r = run("eval " + dir + " --labels " + dir + "/labels.csv --method rcu --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_EQ(j["models"], 2);
  EXPECT_NE(r.out.find("ch\xef\xbf\xbdvre0.off"), std::string::npos) << r.out;
}

TEST(EvalCommand, TableHasThePapersColumns) {
  const CommandRun r = run("eval " + kTosca + "/meshes --labels " + kTosca + "/labels.csv");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("| method | NN | 1st tier | 2nd tier | E-measure | DCG |"),
            std::string::npos);
  EXPECT_NE(r.out.find("| fused |"), std::string::npos);  // the default method
  EXPECT_NE(r.out.find("most frequent wrong first results"), std::string::npos);
}

TEST(EvalCommand, UnknownMethodIsAUsageError) {
  EXPECT_EQ(
      run("eval " + kTosca + "/meshes --labels " + kTosca + "/labels.csv --method x").exit_code, 2);
}

}  // namespace
