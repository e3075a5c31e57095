// The daemon's API keys end to end: the real `reebdex serve` with an admin and a search key (by
// file or from the environment) or none: who may read and write, what is never logged, and that
// without keys it listens only on loopback.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>

#include <chrono>
#include <string>

#include "support/daemon_process.h"
#include "support/http_api_fixture.h"

namespace {

using namespace reebdex::testing;
using nlohmann::json;

TEST_F(HttpApi, KeysGuardReadsAndWrites) {
  auto daemon = start();
  auto c = client(*daemon);
  auto no_key = c->Get("/v1/collections");
  ASSERT_TRUE(no_key);
  EXPECT_EQ(no_key->status, 401);
  EXPECT_EQ(error_code(no_key), "unauthorized");
  EXPECT_EQ(no_key->get_header_value("WWW-Authenticate"), "Bearer");
  auto wrong = c->Get("/v1/collections", bearer("not-a-key"));
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 403);
  EXPECT_EQ(error_code(wrong), "forbidden");
  auto basic = c->Get("/v1/collections", {{"Authorization", "Basic " + kSearchKey}});
  ASSERT_TRUE(basic);
  EXPECT_EQ(basic->status, 401);
  for (const std::string& key : {kSearchKey, kAdminKey}) {
    auto read = c->Get("/v1/collections", bearer(key));
    ASSERT_TRUE(read);
    EXPECT_EQ(read->status, 200) << key;
  }
  auto search_writes =
      c->Post("/v1/collections", bearer(kSearchKey), R"({"name":"a"})", "application/json");
  ASSERT_TRUE(search_writes);
  EXPECT_EQ(search_writes->status, 403);
  EXPECT_EQ(error_code(search_writes), "forbidden");
  auto anonymous_write = c->Post("/v1/collections", R"({"name":"a"})", "application/json");
  ASSERT_TRUE(anonymous_write);
  EXPECT_EQ(anonymous_write->status, 401);
  auto metrics = c->Get("/metrics");
  ASSERT_TRUE(metrics);
  EXPECT_EQ(metrics->status, 401);
  auto snapshot = c->Post("/v1/snapshot", bearer(kSearchKey), "", "application/octet-stream");
  ASSERT_TRUE(snapshot);
  EXPECT_EQ(snapshot->status, 403);
  auto admin_write =
      c->Post("/v1/collections", bearer(kAdminKey), R"({"name":"a"})", "application/json");
  ASSERT_TRUE(admin_write);
  EXPECT_EQ(admin_write->status, 201);
  EXPECT_EQ(daemon->stop(), 0);
  // The log has a line per request, and never a key.
  const std::string log = daemon->log();
  EXPECT_EQ(log.find(kAdminKey), std::string::npos);
  EXPECT_EQ(log.find(kSearchKey), std::string::npos);
  EXPECT_NE(log.find("GET /v1/collections 401"), std::string::npos) << log;
  EXPECT_NE(log.find("POST /v1/collections 201"), std::string::npos) << log;
}

TEST_F(HttpApi, KeysFromTheEnvironment) {
  Daemon daemon({"--db", db(), "--listen", "127.0.0.1:0"}, dir.file("daemon.log"),
                {"REEBDEX_ADMIN_KEY=" + kAdminKey});
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  auto c = client(daemon);
  // Only an admin key: reads are open, writes need it.
  auto read = c->Get("/v1/collections");
  ASSERT_TRUE(read);
  EXPECT_EQ(read->status, 200);
  auto write = c->Post("/v1/collections", R"({"name":"a"})", "application/json");
  ASSERT_TRUE(write);
  EXPECT_EQ(write->status, 401);
  auto admin = c->Post("/v1/collections", bearer(kAdminKey), R"({"name":"a"})", "application/json");
  ASSERT_TRUE(admin);
  EXPECT_EQ(admin->status, 201);
  EXPECT_EQ(daemon.stop(), 0);
}

TEST_F(HttpApi, WithoutKeysOnlyLoopback) {
  {
    Daemon refused({"--db", db(), "--listen", "0.0.0.0:0"}, dir.file("refused.log"));
    EXPECT_EQ(refused.port(), 0);
    EXPECT_EQ(refused.wait_exit(std::chrono::seconds(30)), 2);
    EXPECT_NE(refused.log().find("refusing to listen on 0.0.0.0"), std::string::npos)
        << refused.log();
  }
  auto daemon = start({}, /*keys=*/false);
  EXPECT_NE(daemon->log().find("warning: no keys configured"), std::string::npos);
  auto c = client(*daemon);
  auto write = c->Post("/v1/collections", R"({"name":"open"})", "application/json");
  ASSERT_TRUE(write);
  EXPECT_EQ(write->status, 201);
  EXPECT_EQ(daemon->stop(SIGINT), 0);
}

}  // namespace
