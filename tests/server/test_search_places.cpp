// Searches take a place among --max-searches, at most --max-queued-searches wait for one, and a
// search past that is answered at once with 503 overloaded and Retry-After (issue 30), on the
// real daemon: the refusal changes nothing, and the place comes back when the search holding it
// ends. The holder is a search by a 163,842-vertex mesh analysed whole (a second or more of
// analysis); the test waits for it to hold its place (/metrics) rather than timing anything.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <string>
#include <thread>

#include "support/command_run.h"
#include "support/daemon_process.h"
#include "support/http_testing.h"
#include "support/mesh_encodings.h"
#include "support/shapes.h"

namespace {

using namespace reebdex::testing;

const std::string kWhole = "1000000000";  // --simplify-above: never simplified

TEST(SearchPlaces, ASearchPastTheQueueIsRefusedWithOverloadedAndChangesNothing) {
  TempDir dir("reebdex-places");
  const std::string meshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";
  const std::string db = dir.file("index.db");
  ASSERT_EQ(run_reebdex("index --simplify-above " + kWhole + " --db " + db + " --collection c " +
                        meshes + "cat0.off " + meshes + "dog0.off")
                .exit_code,
            0);
  Daemon daemon({"--db", db, "--listen", "127.0.0.1:0", "--max-searches", "1",
                 "--max-queued-searches", "0", "--simplify-above", kWhole},
                dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  const int port = daemon.port();
  ASSERT_EQ(metric(port, "reebdex_searches_running"), 0);
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(120, 0);
  auto models = client.Get("/v1/collections/c/models");
  ASSERT_TRUE(models && models->status == 200);
  const std::string stored = body_json(models)["results"][0]["id"];

  int held_status = 0;
  std::string held_body;
  std::thread holder([&] {
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(120, 0);
    auto held = client.Post("/v1/collections/c/search?k=2&format=ply",
                            ply_binary(reebdex::shapes::icosphere(7)), "application/octet-stream");
    if (held) held_status = held->status, held_body = held->body;
  });
  // The large upload is read, then its search takes the only place for its analysis.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (metric(port, "reebdex_searches_running") != 1 && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(metric(port, "reebdex_searches_running"), 1);

  auto refused = client.Post("/v1/collections/c/search?k=2&format=off", tosca_mesh("cat1"),
                             "application/octet-stream");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 503) << refused->body;
  EXPECT_EQ(error_code(refused), "overloaded");
  EXPECT_EQ(refused->get_header_value("Retry-After"), "1");
  auto similar = client.Get("/v1/collections/c/models/" + stored + "/similar?k=1");
  ASSERT_TRUE(similar);
  EXPECT_EQ(similar->status, 503) << "a similar search takes a place too: " << similar->body;
  EXPECT_EQ(error_code(similar), "overloaded");
  EXPECT_EQ(metric(port, "reebdex_searches_waiting"), 0) << "a refused search does not wait";

  holder.join();
  EXPECT_EQ(held_status, 200) << held_body;
  EXPECT_EQ(metric(port, "reebdex_searches_running"), 0) << "the place came back";
  auto again = client.Post("/v1/collections/c/search?k=2&format=off", tosca_mesh("cat1"),
                           "application/octet-stream");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200) << again->body;
  EXPECT_EQ(body_json(again)["results"].size(), 2u);
  EXPECT_EQ(metric(port, "reebdex_errors_total{code=\"overloaded\"}"), 2);
  auto after = client.Get("/v1/collections/c/models");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->body, models->body) << "a search stores nothing";
  EXPECT_EQ(daemon.stop(), 0) << daemon.log();
}

}  // namespace
