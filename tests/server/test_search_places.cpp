// Searches take a place among --max-searches, at most --max-queued-searches wait for one, and a
// search past that is answered at once with 503 overloaded and Retry-After, on the
// real daemon: the refusal changes nothing, and the place comes back when the search holding it
// ends; the searches holding a place share the ranking threads. The holder is a search by a
// 163,842-vertex mesh analysed whole (a second or more of analysis); the test waits for it to hold
// its place (/metrics) rather than timing anything.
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

// An index of two TOSCA models whose collection analyses meshes whole.
std::string two_model_index(const TempDir& dir) {
  const std::string meshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";
  const std::string db = dir.file("index.db");
  EXPECT_EQ(run_reebdex("index --simplify-above " + kWhole + " --db " + db + " --collection c " +
                        meshes + "cat0.off " + meshes + "dog0.off")
                .exit_code,
            0);
  return db;
}

// A search that holds a place for its long analysis, from start() until join().
class PlaceHolder {
 public:
  explicit PlaceHolder(int port) : port_(port) {}
  // Returns once the search holds its place (`running` searches hold one then).
  void start(int running) {
    thread_ = std::thread([this] {
      httplib::Client client("127.0.0.1", port_);
      client.set_read_timeout(120, 0);
      auto held =
          client.Post("/v1/collections/c/search?k=2&format=ply",
                      ply_binary(reebdex::shapes::icosphere(7)), "application/octet-stream");
      if (held) status_ = held->status, body_ = held->body;
    });
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (metric(port_, "reebdex_searches_running") != running &&
           std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ASSERT_EQ(metric(port_, "reebdex_searches_running"), running);
  }
  void join() {
    thread_.join();
    EXPECT_EQ(status_, 200) << body_;
  }

 private:
  int port_;
  std::thread thread_;
  int status_ = 0;
  std::string body_;
};

httplib::Result search_cat1(httplib::Client& client) {
  return client.Post("/v1/collections/c/search?k=2&format=off", tosca_mesh("cat1"),
                     "application/octet-stream");
}

TEST(SearchPlaces, ASearchPastTheQueueIsRefusedWithOverloadedAndChangesNothing) {
  TempDir dir("reebdex-places");
  const std::string db = two_model_index(dir);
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

  PlaceHolder holder(port);
  ASSERT_NO_FATAL_FAILURE(holder.start(1));
  auto refused = search_cat1(client);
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
  EXPECT_EQ(metric(port, "reebdex_searches_running"), 0) << "the place came back";
  auto again = search_cat1(client);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200) << again->body;
  EXPECT_EQ(body_json(again)["results"].size(), 2u);
  EXPECT_EQ(metric(port, "reebdex_errors_total{code=\"overloaded\"}"), 2);
  auto after = client.Get("/v1/collections/c/models");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->body, models->body) << "a search stores nothing";
  EXPECT_EQ(daemon.stop(), 0) << daemon.log();
}

// The threads a ranking gets are the budget shared by the searches holding a place: both when
// alone, one each when another search holds a place; the answer is the same either way.
TEST(SearchPlaces, SearchesRunningAtOnceShareTheRankingThreads) {
  TempDir dir("reebdex-places");
  const std::string db = two_model_index(dir);
  Daemon daemon({"--db", db, "--listen", "127.0.0.1:0", "--max-searches", "2", "--ranking-threads",
                 "2", "--simplify-above", kWhole},
                dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  const int port = daemon.port();
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(120, 0);
  auto alone = search_cat1(client);
  ASSERT_TRUE(alone && alone->status == 200);
  EXPECT_EQ(body_json(alone)["ranking_threads"], 2);
  const std::string stored = body_json(alone)["results"][0]["id"];
  auto similar_alone = client.Get("/v1/collections/c/models/" + stored + "/similar?k=1");
  ASSERT_TRUE(similar_alone && similar_alone->status == 200);
  EXPECT_EQ(body_json(similar_alone)["ranking_threads"], 2);

  PlaceHolder holder(port);
  ASSERT_NO_FATAL_FAILURE(holder.start(1));
  auto beside = search_cat1(client);
  ASSERT_TRUE(beside && beside->status == 200) << (beside ? beside->body : "no answer");
  // Conclusive only if the holder still held its place throughout, which its long analysis makes
  // all but certain: it held it before this search began.
  if (metric(port, "reebdex_searches_running") == 1) {
    EXPECT_EQ(body_json(beside)["ranking_threads"], 1);
    EXPECT_EQ(body_json(beside)["results"], body_json(alone)["results"]);
  }
  holder.join();
  EXPECT_EQ(daemon.stop(), 0) << daemon.log();
}

}  // namespace
