// Strict command lines (issue 11): the real `reebdex` executable refuses an unknown flag, a flag
// without its value and a value that does not parse or is out of range, with exit code 2 and a
// message naming the flag, where the hand-written parser before CLI11 ignored the flag or fell
// back to the default. Every command has a --help listing its flags with their defaults; search
// refuses settings flags (a collection has its own); reindex --set changes the analysis.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/pipeline/collection_settings.h"
#include "support/command_run.h"

namespace {

namespace fs = std::filesystem;
using reebdex::testing::CommandRun;
using reebdex::testing::run_reebdex;
using reebdex::testing::run_reebdex_with_stderr;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";
const std::string kLabels = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/labels.csv";
const std::string kMesh = kMeshes + "/horse0.off";

const std::vector<std::string> kCommands = {
    "signature", "bench",      "chart-stats", "eval",        "bench-ranking",
    "serve",     "index",      "search",      "collections", "models",
    "reindex",   "bench-fill", "bench-http",  "bench-soak"};

class CommandLine : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("command-line-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    db_ = (dir_ / "index.db").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A line each command accepts as far as its required arguments go, so that the flag added to
  // it is what decides. None of them may run: every test here adds a refused flag.
  std::string valid_line(const std::string& command) const {
    const std::map<std::string, std::string> lines = {
        {"signature", kMesh},
        {"bench", kMesh},
        {"chart-stats", kMeshes + " --labels " + kLabels},
        {"eval", kMeshes + " --labels " + kLabels},
        {"bench-ranking", kMeshes},
        {"serve", "--db " + db_ + " --listen 127.0.0.1:0"},
        {"index", "--db " + db_ + " --collection c " + kMesh},
        {"search", "--db " + db_ + " --collection c " + kMesh},
        {"collections", "--db " + db_},
        {"models", "--db " + db_ + " --collection c"},
        {"reindex", "--db " + db_},
        {"bench-fill", "--db " + db_ + " --collection c --models 1 " + kMesh},
        {"bench-http", "--port 1 --collection c " + kMesh},
        {"bench-soak", "--port 1 --collection c " + kMesh},
    };
    return command + " " + lines.at(command);
  }

  // Exit 2, `flag` named on stderr with the hint to --help, and nothing done.
  void expect_refused(const std::string& line, const std::string& flag) const {
    SCOPED_TRACE(line);
    const CommandRun r = run_reebdex_with_stderr(line, 30);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(flag), std::string::npos) << r.err;
    const std::string command = line.substr(0, line.find(' '));
    EXPECT_NE(r.err.find("reebdex " + command + " --help"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(db_)) << "the command ran";
  }

  fs::path dir_;
  std::string db_;
};

TEST_F(CommandLine, EveryCommandRefusesAnUnknownFlag) {
  for (const std::string& command : kCommands) {
    // A misspelt setting where the command takes settings, which the old parser ignored.
    const bool takes_settings =
        command == "signature" || command == "eval" || command == "index" || command == "serve";
    const std::string flag = takes_settings ? "--persistance" : "--bogus";
    expect_refused(valid_line(command) + " " + flag + " 0.1", "unknown flag " + flag);
  }
  // The misspelling is answered with the flag meant.
  const CommandRun r = run_reebdex_with_stderr(valid_line("signature") + " --persistance 0.1");
  EXPECT_NE(r.err.find("did you mean --persistence?"), std::string::npos) << r.err;
}

TEST_F(CommandLine, ValuesThatDoNotParseOrAreOutOfRangeAreRefused) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {valid_line("signature") + " --persistence abc", "--persistence"},
      {valid_line("signature") + " --persistence 0", "--persistence"},  // must be above 0
      {valid_line("signature") + " --persistence", "--persistence"},    // no value
      {valid_line("signature") + " --max-vertices 12.5", "--max-vertices"},
      {valid_line("signature") + " --chart-metric cosine", "--chart-metric"},
      {valid_line("signature") + " --normalise=maybe", "--normalise"},
      {valid_line("signature") + " --charts 1,x", "--charts"},
      {valid_line("bench") + " --runs 0", "--runs"},
      {valid_line("bench") + " --subdivide x", "--subdivide"},
      {valid_line("chart-stats") + " --persistence 0.05,x", "--persistence"},
      {valid_line("eval") + " --threads -1", "--threads"},
      {valid_line("eval") + " --method rcu,x", "--method"},
      {valid_line("eval") + " --unmatched-price abc", "--unmatched-price"},
      {valid_line("bench-ranking") + " --runs 0", "--runs"},
      {valid_line("serve") + " --max-body 12q", "--max-body"},
      {valid_line("serve") + " --threads -1", "--threads"},
      {valid_line("serve") + " --listen localhost", "--listen"},
      {valid_line("serve") + " --read-timeout 0", "--read-timeout"},
      {valid_line("serve") + " --max-analysis-seconds -1", "--max-analysis-seconds"},
      {valid_line("serve") + " --feature-radius 2", "--feature-radius"},
      {valid_line("index") + " --threads x", "--threads"},
      {valid_line("index") + " --min-vertices -5", "--min-vertices"},
      {valid_line("search") + " -k x", "-k"},
      {valid_line("search") + " -k 0", "-k"},
      {valid_line("models") + " --limit 0", "--limit"},
      {valid_line("models") + " --offset -1", "--offset"},
      {valid_line("reindex") + " --threads many", "--threads"},
      {valid_line("bench-fill") + " --models 0", "--models"},
      {"bench-http --port 70000 --collection c " + kMesh, "--port"},
      {valid_line("bench-http") + " --clients 0", "--clients"},
      {valid_line("bench-soak") + " --seconds 0", "--seconds"},
      {valid_line("bench-soak") + " --window x", "--window"},
      // Each valid alone, contradictory together: the default ranking by the spectrum with no
      // eigenvalues kept would make every collection the daemon creates refuse its settings.
      {valid_line("serve") + " --eigenvalues 0", "eigenvalues must be at least 1"},
      {valid_line("index") + " --eigenvalues 0 --ranking spectral",
       "eigenvalues must be at least 1"},
      // The rigid term's setting is a share, the ranking one of five.
      {valid_line("index") + " --rigid-weight 1.5", "--rigid-weight"},
      {valid_line("index") + " --ranking panorama", "--ranking"},
  };
  for (const auto& [line, flag] : cases) expect_refused(line, flag);
}

TEST_F(CommandLine, MissingRequiredArgumentsAreRefused) {
  expect_refused("index --collection c " + kMesh, "--db");
  expect_refused("search --db " + db_ + " " + kMesh, "--collection");
  expect_refused("eval " + kMeshes, "--labels");
  expect_refused("signature", "MESH");
}

// The help of every command lists its flags; the defaults shown are the ones it uses.
TEST_F(CommandLine, EveryCommandHasHelpWithItsDefaults) {
  std::map<std::string, std::string> help;
  for (const std::string& command : kCommands) {
    SCOPED_TRACE(command);
    const CommandRun r = run_reebdex(command + " --help");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("Usage: reebdex " + command), std::string::npos) << r.out;
    help[command] = r.out;
    // -h is the same, and asking for help wins over an error elsewhere on the line.
    EXPECT_EQ(run_reebdex(command + " -h").out, r.out);
    EXPECT_EQ(run_reebdex(command + " --bogus --help").exit_code, 0);
  }
  // The text of `flag` in a help: its line, and the next one when its description is there.
  auto line_of = [](const std::string& text, const std::string& flag) {
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("  " + flag + " ", 0) == 0 || line.rfind("  " + flag + ",", 0) == 0) {
        std::string next;
        std::getline(lines, next);
        return next.rfind("      ", 0) == 0 ? line + "\n" + next : line;
      }
    return std::string();
  };
  EXPECT_NE(line_of(help["signature"], "--persistence").find("0.07"), std::string::npos);
  EXPECT_NE(line_of(help["serve"], "--listen").find("127.0.0.1:8080"), std::string::npos);
  EXPECT_NE(line_of(help["serve"], "--max-body").find("64m"), std::string::npos);
  EXPECT_NE(line_of(help["serve"], "--max-queued-searches").find("64"), std::string::npos);
  EXPECT_NE(line_of(help["search"], "-k").find("10"), std::string::npos);
  EXPECT_NE(line_of(help["bench"], "--runs").find("11"), std::string::npos);
  EXPECT_NE(line_of(help["bench-soak"], "--searchers").find("16"), std::string::npos);
  EXPECT_NE(line_of(help["eval"], "--method").find("rcu"), std::string::npos);
  EXPECT_NE(help["reindex"].find("--set KEY=VALUE"), std::string::npos);

  // Every user-settable setting, from the one table, with its default, on the commands that take
  // settings; none on search.
  const reebdex::CollectionSettings defaults;
  for (const auto& spec : reebdex::collection_setting_specs()) {
    std::string flag = "--" + std::string(spec.name);
    std::replace(flag.begin(), flag.end(), '_', '-');
    SCOPED_TRACE(flag);
    if (!spec.user_settable) {
      EXPECT_EQ(help["signature"].find(flag), std::string::npos);
      continue;
    }
    const std::string value = reebdex::setting_text(defaults, spec.name);
    const std::string shown =
        spec.kind == reebdex::SettingKind::boolean ? "(default " + value + ")" : "=" + value;
    for (const char* command : {"signature", "bench", "eval", "index", "serve", "bench-ranking"}) {
      const std::string text = line_of(help[command], flag);
      ASSERT_FALSE(text.empty()) << command;
      EXPECT_NE(text.find(shown), std::string::npos) << command << ": " << text;
      EXPECT_NE(text.find(spec.help), std::string::npos) << command << ": " << text;
    }
    EXPECT_EQ(help["search"].find(flag), std::string::npos);
  }
}

TEST_F(CommandLine, TopLevelHelpListsEveryCommand) {
  for (const char* line : {"--help", "help", "-h"}) {
    const CommandRun r = run_reebdex(line);
    EXPECT_EQ(r.exit_code, 0) << line;
    for (const std::string& command : kCommands)
      EXPECT_NE(r.out.find("  " + command + " "), std::string::npos) << line << ": " << command;
  }
  EXPECT_EQ(run_reebdex("").exit_code, 2);
  EXPECT_EQ(run_reebdex("sign").exit_code, 2);
}

// A collection's settings are its own: search takes none, and says where they are changed.
TEST_F(CommandLine, SearchRefusesSettingsFlags) {
  const std::vector<std::pair<std::string, std::string>> settings = {
      {"--persistence 0.1", "--persistence"},
      {"--no-area-weight", "--area-weight"},
      {"--chart-metric l1", "--chart-metric"},
      {"--max-vertices 1000", "--max-vertices"},
      {"--normalise", "--normalise"}};
  for (const auto& [setting, flag] : settings) {
    const std::string line = valid_line("search") + " " + setting;
    expect_refused(line, flag);
    const CommandRun r = run_reebdex_with_stderr(line);
    EXPECT_NE(r.err.find("collection's own settings"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("reebdex reindex --set"), std::string::npos) << r.err;
  }
}

TEST_F(CommandLine, ReindexRefusesUnknownOrBadSettings) {
  expect_refused(valid_line("reindex") + " --set persistance=0.1", "persistance");
  expect_refused(valid_line("reindex") + " --set persistence=abc", "persistence");
  expect_refused(valid_line("reindex") + " --set persistence", "KEY=VALUE");
  expect_refused(valid_line("reindex") + " --set signature_version=3", "signature_version");
  expect_refused(valid_line("reindex") + " --persistence 0.1", "--set persistence=");
}

// The old switch and value forms of the settings still parse, and reach the analysis.
TEST_F(CommandLine, SettingsFlagsReachTheAnalysis) {
  EXPECT_EQ(run_reebdex("signature --json --no-area-weight --normalise --split-disks "
                        "--chart-metric l1 --unmatched free --unmatched-price 0.3 "
                        "--attribute-weight 1 --feature-radius 0.05 " +
                        kMesh)
                .exit_code,
            0);
  const CommandRun capped = run_reebdex("signature --json --max-vertices 1000 " + kMesh);
  EXPECT_EQ(capped.exit_code, 1);
  EXPECT_EQ(nlohmann::json::parse(capped.out)["error"]["code"], "mesh_too_many_vertices");
  auto charts = [](const std::string& flags) {
    const CommandRun r = run_reebdex("signature --json " + flags + " " + kMeshes + "/dog0.off");
    return r.exit_code == 0 ? nlohmann::json::parse(r.out)["charts"].size() : 0;
  };
  EXPECT_NE(charts(""), charts("--persistence 0.2"));
  EXPECT_EQ(charts("--persistence 0.2"), charts("--persistence=0.2"));
}

// The chart count of each model, from `reebdex models`.
std::map<std::string, int> chart_counts(const std::string& db, const std::string& collection) {
  std::map<std::string, int> counts;
  std::istringstream lines(run_reebdex("models --db " + db + " --collection " + collection).out);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> fields;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, '\t');) fields.push_back(cell);
    if (fields.size() >= 4) counts[fields[0]] = std::stoi(fields[3]);
  }
  return counts;
}

TEST_F(CommandLine, ReindexSetChangesTheAnalysisOfOneCollectionOrAll) {
  const std::vector<std::string> meshes = {"dog0.off", "wolf0.off", "cat0.off"};
  std::string files;
  for (const auto& m : meshes) files += " " + kMeshes + "/" + m;
  ASSERT_EQ(run_reebdex("index --db " + db_ + " --collection a" + files).exit_code, 0);
  ASSERT_EQ(run_reebdex("index --db " + db_ + " --collection b " + kMeshes + "/dog0.off").exit_code,
            0);
  const auto before = chart_counts(db_, "a");
  ASSERT_EQ(before.size(), 3u);

  CommandRun r = run_reebdex_with_stderr("reindex --db " + db_ + " --set persistence=0.1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("a: 3 models reindexed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("b: 1 models reindexed"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("now persistence = 0.1"), std::string::npos) << r.err;

  // Only collection a, at a persistence that changes dog0's charts; '-' or '_' in the key.
  r = run_reebdex_with_stderr("reindex --db " + db_ +
                              " --collection a --set persistence=0.2 --set feature-radius=0.1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("a: 3 models reindexed"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("b: "), std::string::npos) << r.err;
  const auto after = chart_counts(db_, "a");
  for (const auto& m : meshes) {
    const CommandRun s = run_reebdex("signature --json --persistence 0.2 " + kMeshes + "/" + m);
    ASSERT_EQ(s.exit_code, 0);
    EXPECT_EQ(after.at(m), int(nlohmann::json::parse(s.out)["charts"].size())) << m;
  }
  EXPECT_NE(after.at("dog0.off"), before.at("dog0.off")) << "persistence 0.2 changes nothing";
  // b kept the persistence of the first reindex, 0.1.
  const CommandRun at_01 =
      run_reebdex("signature --json --persistence 0.1 " + kMeshes + "/dog0.off");
  EXPECT_EQ(chart_counts(db_, "b").at("dog0.off"),
            int(nlohmann::json::parse(at_01.out)["charts"].size()));
  // The collection's settings now are 0.2: indexing into it with others is refused, with them
  // (or none) it goes on.
  r = run_reebdex_with_stderr("index --db " + db_ + " --collection a --persistence 0.3" + files);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("settings_differ"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("persistence = 0.2"), std::string::npos) << r.err;
  EXPECT_EQ(
      run_reebdex("index --db " + db_ + " --collection a --persistence 0.2" + files).exit_code, 0);

  EXPECT_EQ(run_reebdex("reindex --db " + db_ + " --collection nope").exit_code, 1);
}

}  // namespace
