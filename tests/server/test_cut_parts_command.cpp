// `reebdex cut-parts` and `reebdex eval --parts` as a user runs them (the partial benchmark,
// docs/matching.md): open parts cut around the feature points of labelled TOSCA meshes, named
// after their source and labelled with its class; none refused when analysed; and eval ranks them
// against the wholes, each part's source left out, in both modes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "core/matching/distance_options.h"
#include "core/pipeline/mesh_analysis.h"
#include "support/command_run.h"

namespace {

namespace fs = std::filesystem;
using reebdex::testing::run_reebdex;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";

TEST(CutPartsCommand, PartsAreOpenLabelledAfterTheirSourceAndRankedInBothModes) {
  const fs::path dir = fs::path(::testing::TempDir()) / "cut-parts";
  fs::remove_all(dir);
  fs::create_directories(dir / "wholes");
  std::ofstream labels(dir / "labels.csv");
  labels << "file,class\ncat0.off,cat\ncat1.off,cat\ndog0.off,dog\nhorse0.off,horse\n";
  labels.close();
  for (const char* name : {"cat0.off", "cat1.off", "dog0.off", "horse0.off"})
    fs::copy_file(kMeshes + "/" + name, dir / "wholes" / name);
  const auto cut = run_reebdex("cut-parts " + (dir / "wholes").string() + " --labels " +
                               (dir / "labels.csv").string() + " --out " +
                               (dir / "parts").string() + " --parts 2");
  ASSERT_EQ(cut.exit_code, 0) << cut.out;
  EXPECT_NE(cut.out.find("8 parts written"), std::string::npos) << cut.out;

  std::ifstream part_labels(dir / "parts" / "labels.csv");
  std::stringstream rows;
  rows << part_labels.rdbuf();
  EXPECT_EQ(rows.str(),
            "file,class\ncat0-part0.off,cat\ncat0-part1.off,cat\ncat1-part0.off,cat\n"
            "cat1-part1.off,cat\ndog0-part0.off,dog\ndog0-part1.off,dog\nhorse0-part0.off,horse\n"
            "horse0-part1.off,horse\n");
  for (const char* part : {"cat0-part0.off", "dog0-part1.off"}) {
    SCOPED_TRACE(part);
    // Open as cut, and analysed all the same (capped or wrapped, never refused).
    reebdex::AnalysisOptions strict_options;
    strict_options.repair = reebdex::RepairMode::strict;
    strict_options.clean.max_hole_area_fraction = 0;  // no cap either: the cut as it is
    const auto strict = reebdex::analyse_mesh_file((dir / "parts" / part).string(), strict_options);
    ASSERT_FALSE(strict);
    EXPECT_EQ(strict.error().code, "mesh_open");
    EXPECT_TRUE(reebdex::analyse_mesh_file((dir / "parts" / part).string()));
  }

  const auto eval = run_reebdex("eval " + (dir / "wholes").string() + " --labels " +
                                (dir / "labels.csv").string() + " --parts " +
                                (dir / "parts").string() + " --mode partial");
  ASSERT_EQ(eval.exit_code, 0) << eval.out;
  EXPECT_NE(eval.out.find("8 parts ranked against 4 models, 0 parts refused"), std::string::npos)
      << eval.out;
  EXPECT_NE(eval.out.find("| global | "), std::string::npos) << eval.out;
  EXPECT_NE(eval.out.find("| partial | "), std::string::npos) << eval.out;

  // `reebdex search --mode partial` with a part: analysed as one (capped, not refused) and ranked
  // by containment: no distance above the partial price (the whole part left over costs 0.05 of
  // its area, 1), the nearest matching some chart; globally the same part is far from everything
  // (the models' other charts cost their area). The default stays global.
  const std::string db = (dir / "index.db").string();
  ASSERT_EQ(run_reebdex("index --db " + db + " --collection c --labels " +
                        (dir / "labels.csv").string() + " " + (dir / "wholes").string())
                .exit_code,
            0);
  const std::string part = (dir / "parts" / "dog0-part1.off").string();
  const auto partial =
      run_reebdex("search --db " + db + " --collection c --mode partial --json -k 4 " + part);
  ASSERT_EQ(partial.exit_code, 0) << partial.out;
  const nlohmann::json contained = nlohmann::json::parse(partial.out);
  EXPECT_EQ(contained["mode"], "partial");
  ASSERT_EQ(contained["results"].size(), 4u);
  EXPECT_FALSE(contained["results"][0]["matches"].empty()) << partial.out;
  for (const nlohmann::json& r : contained["results"])
    EXPECT_LE(r["distance"].get<double>(), reebdex::kPartialUnmatchedPrice + 1e-9) << partial.out;
  const auto global = run_reebdex("search --db " + db + " --collection c --json -k 4 " + part);
  ASSERT_EQ(global.exit_code, 0) << global.out;
  const nlohmann::json whole = nlohmann::json::parse(global.out);
  EXPECT_EQ(whole["mode"], "global");
  for (const nlohmann::json& r : whole["results"])
    EXPECT_GT(r["distance"].get<double>(), 10 * reebdex::kPartialUnmatchedPrice) << global.out;
  const auto bad = run_reebdex("search --db " + db + " --collection c --mode part " + part);
  EXPECT_NE(bad.exit_code, 0);
  fs::remove_all(dir);
}

}  // namespace
