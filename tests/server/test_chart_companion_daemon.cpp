// The charts companion through the real daemon on a loopback port: once ready it writes the
// companion beside the index and says so; the next start reads it, says so, and answers a search
// exactly as the start from the rows did; after a write the next start reads the rows again (and
// says why), serves the write, and writes the companion anew, and again once writes have stopped
// for --charts-companion-after; --no-charts-companion does neither.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "support/command_run.h"
#include "support/daemon_process.h"
#include "support/http_testing.h"

namespace reebdex {
namespace {

using namespace testing;
using nlohmann::json;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";

bool log_says(const Daemon& daemon, const std::string& text) {
  for (int i = 0; i < 600; ++i) {
    if (daemon.log().find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

json search(const Daemon& daemon, const std::string& mesh) {
  httplib::Client client("127.0.0.1", daemon.port());
  auto answer = client.Post("/v1/collections/c/search?format=off&k=10", read_file(kMeshes + mesh),
                            "application/octet-stream");
  EXPECT_TRUE(answer && answer->status == 200) << (answer ? answer->body : "no answer");
  json results = json::array();
  if (!answer || answer->status != 200) return results;
  const json body = json::parse(answer->body);
  for (const json& r : body["results"]) results.push_back({r["id"], r["distance"]});
  return results;
}

TEST(ChartCompanionDaemon, WrittenOnceReadyReadByTheNextStartAndRenewedAfterAWrite) {
  TempDir dir("reebdex-companion");
  const std::string db = dir.file("idx.db");
  ASSERT_EQ(run_reebdex("index --db " + db + " --collection c " + kMeshes + "cat0.off " + kMeshes +
                        "cat1.off " + kMeshes + "dog0.off " + kMeshes + "horse0.off")
                .exit_code,
            0);
  const std::vector<std::string> serve = {"--db", db, "--listen", "127.0.0.1:0"};
  json from_rows;
  {
    Daemon daemon(serve, dir.file("first.log"));
    ASSERT_GT(daemon.port(), 0) << daemon.log();
    EXPECT_NE(
        daemon.log().find("its models read from its rows (the charts companion: there is none"),
        std::string::npos)
        << daemon.log();
    ASSERT_TRUE(log_says(daemon, "wrote the charts companion")) << daemon.log();
    EXPECT_TRUE(std::filesystem::exists(db + ".reebdex-charts"));
    from_rows = search(daemon, "cat2.off");
    ASSERT_EQ(from_rows.size(), 4u);
    EXPECT_EQ(daemon.stop(), 0);
  }
  {
    Daemon daemon(serve, dir.file("second.log"));
    ASSERT_GT(daemon.port(), 0) << daemon.log();
    EXPECT_NE(daemon.log().find("its models read from the charts companion"), std::string::npos)
        << daemon.log();
    EXPECT_EQ(search(daemon, "cat2.off"), from_rows);
    ASSERT_TRUE(log_says(daemon, "the charts companion is current")) << daemon.log();
    httplib::Client client("127.0.0.1", daemon.port());
    auto put = client.Put("/v1/collections/c/models/wolf0?format=off",
                          read_file(kMeshes + "wolf0.off"), "application/octet-stream");
    ASSERT_TRUE(put && put->status / 100 == 2) << (put ? put->body : "no answer");
    EXPECT_EQ(daemon.stop(), 0);
    EXPECT_EQ(daemon.log().find("wrote the charts companion"), std::string::npos)
        << "the companion it read was current until the put: " << daemon.log();
  }
  {
    std::vector<std::string> soon = serve;
    soon.insert(soon.end(), {"--charts-companion-after", "1"});
    Daemon daemon(soon, dir.file("third.log"));
    ASSERT_GT(daemon.port(), 0) << daemon.log();
    EXPECT_NE(daemon.log().find("its models read from its rows (the charts companion: it was "
                                "written at another generation"),
              std::string::npos)
        << daemon.log();
    EXPECT_EQ(search(daemon, "cat2.off").size(), 5u);
    EXPECT_TRUE(log_says(daemon, "wrote the charts companion")) << daemon.log();
    // A write makes it stale; a second without another, and it is written again.
    httplib::Client client("127.0.0.1", daemon.port());
    auto put = client.Put("/v1/collections/c/models/wolf1?format=off",
                          read_file(kMeshes + "wolf1.off"), "application/octet-stream");
    ASSERT_TRUE(put && put->status / 100 == 2) << (put ? put->body : "no answer");
    const std::string once = "wrote the charts companion";
    bool twice = false;
    for (int i = 0; i < 300 && !twice; ++i) {
      const std::string log = daemon.log();
      twice = log.find(once, log.find(once) + 1) != std::string::npos;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    EXPECT_TRUE(twice) << daemon.log();
    EXPECT_EQ(daemon.stop(), 0);
  }
  {
    Daemon daemon(serve, dir.file("fourth.log"));
    ASSERT_GT(daemon.port(), 0) << daemon.log();
    EXPECT_NE(daemon.log().find("its models read from the charts companion"), std::string::npos)
        << daemon.log();
    EXPECT_EQ(search(daemon, "cat2.off").size(), 6u) << "wolf1, written before the companion";
    EXPECT_EQ(daemon.stop(), 0);
  }
  // Asked not to, a daemon neither reads the current companion nor writes one.
  std::vector<std::string> without = serve;
  without.push_back("--no-charts-companion");
  Daemon daemon(without, dir.file("fifth.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  EXPECT_EQ(search(daemon, "cat2.off").size(), 6u);
  EXPECT_EQ(daemon.stop(), 0);
  EXPECT_EQ(daemon.log().find("charts companion"), std::string::npos) << daemon.log();
}

}  // namespace
}  // namespace reebdex
