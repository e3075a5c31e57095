// Running the daemon: the real `reebdex serve` restarted on its index (same answers), its
// snapshot served as an index of its own, its metrics, and SIGTERM with a request in flight.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "support/daemon_process.h"
#include "support/http_api_fixture.h"
#include "support/raw_http.h"

namespace {

using namespace reebdex::testing;
using nlohmann::json;
namespace fs = std::filesystem;

TEST_F(HttpApi, RestartFindsTheModelsAgain) {
  json before;
  {
    auto daemon = start();
    auto c = client(*daemon);
    index_animals(*c);
    auto r = c->Post("/v1/collections/tosca/search?k=12&format=off", bearer(kSearchKey),
                     mesh("horse6"), "application/octet-stream");
    ASSERT_TRUE(r);
    before = body_json(r)["results"];
    EXPECT_EQ(daemon->stop(), 0) << daemon->log();
  }
  auto daemon = start();
  auto c = client(*daemon);
  auto list = c->Get("/v1/collections/tosca/models?limit=100", bearer(kSearchKey));
  ASSERT_TRUE(list);
  EXPECT_EQ(body_json(list)["total"], 12);
  auto r = c->Post("/v1/collections/tosca/search?k=12&format=off", bearer(kSearchKey),
                   mesh("horse6"), "application/octet-stream");
  ASSERT_TRUE(r);
  const json after = body_json(r)["results"];
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i]["id"], before[i]["id"]);
    EXPECT_NEAR(after[i]["distance"].get<double>(), before[i]["distance"].get<double>(), 1e-6);
  }
  EXPECT_EQ(daemon->stop(), 0);
}

// The copy POST /v1/snapshot writes beside the index is named after it: with an index name of 228
// bytes the review's copy name passed the file system's 255 and the snapshot answered 500.
TEST_F(HttpApi, ASnapshotOfAnIndexWithALongNameIsServed) {
  const std::string db = dir.file(std::string(220, 'i') + ".sqlite3");
  std::ofstream(dir.file("admin.key")) << kAdminKey << "\n";
  Daemon daemon({"--db", db, "--listen", "127.0.0.1:0", "--admin-key-file", dir.file("admin.key")},
                dir.file("long.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  auto c = client(daemon);
  auto r = c->Post("/v1/snapshot", bearer(kAdminKey), "", "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->body.substr(0, 16), std::string("SQLite format 3\0", 16));
}

TEST_F(HttpApi, SnapshotIsAnIndexOfItsOwn) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "tosca");
  add(*c, "tosca", "cat0", "cat");
  add(*c, "tosca", "horse0", "horse");
  auto r = c->Post("/v1/snapshot", bearer(kAdminKey), "", "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/vnd.sqlite3");
  ASSERT_GT(r->body.size(), 16u);
  EXPECT_EQ(r->body.substr(0, 16), std::string("SQLite format 3\0", 16));
  EXPECT_EQ(daemon->stop(), 0);
  // Nothing left behind next to the database.
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find("snapshot"), std::string::npos) << entry.path();

  // The copy serves on its own, as a read replica would.
  const std::string copy = dir.file("copy.sqlite3");
  std::ofstream(copy, std::ios::binary) << r->body;
  Daemon replica(
      {"--db", copy, "--listen", "127.0.0.1:0", "--search-key-file", dir.file("search.key")},
      dir.file("replica.log"));
  ASSERT_GT(replica.port(), 0) << replica.log();
  auto rc = client(replica);
  auto similar = rc->Get("/v1/collections/tosca/models/cat0/similar?k=1", bearer(kSearchKey));
  ASSERT_TRUE(similar);
  ASSERT_EQ(similar->status, 200) << similar->body;
  EXPECT_EQ(body_json(similar)["results"][0]["id"], "horse0");
  EXPECT_EQ(replica.stop(), 0);
}

TEST_F(HttpApi, MetricsCountRequestsModelsAndSignatures) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "tosca");
  add(*c, "tosca", "cat0", "cat");
  c->Get("/nothing");
  // A request is counted when its log line is written, just after its response, possibly after a
  // later request's on another worker (seen under load): poll for both.
  std::string m;
  for (int i = 0; i < 100; ++i) {
    auto r = c->Get("/metrics", bearer(kSearchKey));
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200);
    m = r->body;
    if (m.find("status=\"404\"") != std::string::npos &&
        m.find("/v1/collections/{collection}/models\",status=\"201\"") != std::string::npos)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_NE(m.find("reebdex_requests_total{route=\"/v1/collections/{collection}/models\","
                   "status=\"201\"} 1"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("reebdex_requests_total{route=\"unmatched\",status=\"404\"} 1"),
            std::string::npos);
  EXPECT_NE(m.find("reebdex_request_duration_seconds_bucket{route=\"/v1/collections\",le="),
            std::string::npos);
  EXPECT_NE(m.find("reebdex_models{collection=\"tosca\"} 1"), std::string::npos);
  EXPECT_NE(m.find("reebdex_signature_seconds_count 1"), std::string::npos);
  EXPECT_NE(m.find("reebdex_errors_total{code=\"not_found\"} 1"), std::string::npos);
  EXPECT_EQ(daemon->stop(), 0);
}

TEST_F(HttpApi, SigtermLetsTheRequestInFlightFinish) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "tosca");
  add(*c, "tosca", "cat0", "cat");
  // A search whose body arrives slowly: SIGTERM comes while it is being received. The request
  // asks for 100 Continue, so the test knows a worker holds it before the signal is sent
  // (a client's first bytes alone may still sit in the accept queue, which stop() drops).
  const std::string query = mesh("cat1");
  const int fd = reebdex::testing::connect_to(daemon->port());
  ASSERT_GE(fd, 0);
  const std::string head =
      "POST /v1/collections/tosca/search?k=1&format=off HTTP/1.1\r\n"
      "Host: x\r\nAuthorization: Bearer " +
      kSearchKey + "\r\nContent-Length: " + std::to_string(query.size()) +
      "\r\nExpect: 100-continue\r\nConnection: close\r\n\r\n";
  ASSERT_EQ(::send(fd, head.data(), head.size(), MSG_NOSIGNAL), ssize_t(head.size()));
  const auto continued = reebdex::testing::read_head(fd, std::chrono::seconds(30));
  ASSERT_EQ(continued.status, 100) << continued.head;
  const auto stopping = std::chrono::steady_clock::now();
  ::kill(daemon->pid(), SIGTERM);
  for (std::size_t offset = 0; offset < query.size(); offset += 64 << 10) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::size_t n = std::min<std::size_t>(64 << 10, query.size() - offset);
    ASSERT_EQ(::send(fd, query.data() + offset, n, MSG_NOSIGNAL), ssize_t(n));
  }
  const auto answer = reebdex::testing::read_response(fd, std::chrono::seconds(60));
  ::close(fd);
  EXPECT_EQ(answer.status, 200) << answer.head;
  EXPECT_EQ(json::parse(answer.body, nullptr, false)["results"][0]["id"], "cat0") << answer.body;
  EXPECT_EQ(daemon->wait_exit(std::chrono::seconds(30)), 0) << daemon->log();
  EXPECT_LT(std::chrono::steady_clock::now() - stopping, std::chrono::seconds(20));
  EXPECT_NE(daemon->log().find("SIGTERM, stopping"), std::string::npos);
}

}  // namespace
