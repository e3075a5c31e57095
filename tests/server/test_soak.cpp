// A bounded soak of the real daemon: 16 search clients and 2 writers (adding models and
// deleting older ones) for 30 s through `reebdex bench-soak`. Checks: not one 5xx or dropped
// connection, every request answered, and resident memory levelling off (a leak of a mesh per
// request would double it between a third of the way and the end, and an arena per worker would
// add 150 MB). p99 and memory are printed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "support/command_run.h"
#include "support/daemon_process.h"
#include "support/http_testing.h"

namespace {

using namespace reebdex::testing;

TEST(Soak, SixteenSearchersAndTwoWritersFor30Seconds) {
  TempDir dir("reebdex-soak");
  const std::string meshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";
  std::string indexed;
  for (const char* name :
       {"cat0", "cat3", "centaur0", "david0", "david6", "dog0", "dog3", "gorilla_01", "horse0",
        "horse10", "michael0", "michael5", "victoria0", "victoria4", "wolf0"})
    indexed += " " + meshes + name + ".off";
  ASSERT_EQ(
      run_reebdex("index --db " + dir.file("index.db") + " --collection soak" + indexed).exit_code,
      0);
  Daemon daemon({"--db", dir.file("index.db"), "--listen", "127.0.0.1:0"}, dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();

  const CommandRun soak = run_reebdex(
      "bench-soak --json --seconds 30 --searchers 16 --writers 2 --collection soak --port " +
      std::to_string(daemon.port()) + " " + meshes + "cat1.off " + meshes + "david1.off " + meshes +
      "horse5.off " + meshes + "michael1.off " + meshes + "dog1.off");
  const auto result = nlohmann::json::parse(soak.out, nullptr, false);
  ASSERT_TRUE(result.is_object()) << soak.out;
  std::printf("%s\n", result.dump(1).c_str());
  for (const char* kind : {"search", "add_model", "delete_model"}) {
    const auto& k = result[kind];
    EXPECT_EQ(k["server_errors"], 0) << kind;
    EXPECT_EQ(k["no_answer"], 0) << kind;
    EXPECT_EQ(k["client_errors"], 0) << kind;
    EXPECT_GT(k["ok"].get<int>(), 0) << kind;
  }
  EXPECT_GT(result["search"]["ok"].get<int>(), 200);
  EXPECT_EQ(soak.exit_code, 0);

  const auto memory = result["resident_bytes"].get<std::vector<double>>();
  ASSERT_GT(memory.size(), 20u);  // one a second
  const double third = memory[memory.size() / 3], end = memory.back();
  EXPECT_GT(third, 0);
  EXPECT_LT(end - third, 0.5 * third)
      << "resident memory grew from " << third / (1 << 20) << " MB to " << end / (1 << 20) << " MB";
  // And an absolute bound: glibc's default of up to 8 malloc arenas per core, each keeping its
  // peak, ended this load at 237-257 MB; one arena per core ends it at 83-86 MB.
  EXPECT_LT(end - memory.front(), 150.0 * (1 << 20))
      << "resident memory grew by " << (end - memory.front()) / (1 << 20) << " MB";
  httplib::Client health("127.0.0.1", daemon.port());
  auto h = health.Get("/health");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->status, 200);
  EXPECT_EQ(daemon.stop(), 0) << daemon.log();
}

}  // namespace
