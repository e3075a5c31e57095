// Analyses are cut short (issue 10), on the real daemon: one over --max-analysis-seconds is
// answered 503 analysis_timeout, frees its place and leaves the index as it was; ?geometry=1 is
// refused past its bound with 422 geometry_too_large, and a large analysis's memory is given
// back once it is answered; one whose client has gone is abandoned within two seconds (this
// last one needs the connection check that serve_command wires into ApiContext::client_gone,
// `serving_client_gone` of api/http_server.h on the main branch: it fails without it).
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "support/command_run.h"
#include "support/daemon_process.h"
#include "support/http_testing.h"
#include "support/mesh_encodings.h"
#include "support/raw_http.h"
#include "support/shapes.h"

namespace {

using namespace reebdex::testing;
using Clock = std::chrono::steady_clock;

// 655,362 vertices and 1,310,720 triangles (25 MB of binary PLY): 3-5 s of analysis on the
// project's 2-core machine, more than the 1 s limit below and more than the geometry bound,
// analysed whole (kWhole: simplified to 100,000 vertices it would be neither).
const std::string& large_mesh() {
  static const std::string bytes = ply_binary(reebdex::shapes::icosphere(8));
  return bytes;
}

const std::string kWhole = "1000000000";  // --simplify-above: never simplified

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string index_with_two_models(const TempDir& dir) {
  const std::string meshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";
  const std::string db = dir.file("index.db");
  EXPECT_EQ(run_reebdex("index --simplify-above " + kWhole + " --db " + db +
                        " --collection limits " + meshes + "cat0.off " + meshes + "dog0.off")
                .exit_code,
            0);
  return db;
}

TEST(AnalysisLimits, AnAnalysisOverTheTimeLimitIs503AndChangesNothing) {
  TempDir dir("reebdex-limits");
  const std::string db = index_with_two_models(dir);
  // One analysis at a time: the search after the timeout proves that its place was freed.
  Daemon daemon({"--db", db, "--listen", "127.0.0.1:0", "--max-analysis-seconds", "1",
                 "--max-analyses", "1", "--simplify-above", kWhole},
                dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  httplib::Client client("127.0.0.1", daemon.port());
  client.set_read_timeout(60, 0);
  auto before = client.Get("/v1/collections/limits/models");
  ASSERT_TRUE(before && before->status == 200);

  const auto start = Clock::now();
  auto r = client.Post("/v1/collections/limits/models?id=big&format=ply", large_mesh(),
                       "application/octet-stream");
  const double seconds = seconds_since(start);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 503) << r->body;
  EXPECT_EQ(error_code(r), "analysis_timeout");
  EXPECT_LT(seconds, 1 + 3.0) << "the analysis was not stopped at its limit";
  EXPECT_EQ(metric(daemon.port(), "reebdex_analyses_stopped_total{reason=\"timeout\"}"), 1);

  auto health = client.Get("/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  auto after = client.Get("/v1/collections/limits/models");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->body, before->body) << "the index changed";
  auto search = client.Post("/v1/collections/limits/search?k=2&format=off", tosca_mesh("cat1"),
                            "application/octet-stream");
  ASSERT_TRUE(search);
  EXPECT_EQ(search->status, 200) << search->body;
  EXPECT_EQ(daemon.stop(), 0) << daemon.log();
}

TEST(AnalysisLimits, GeometryOverTheBoundIsRefusedWith422) {
  TempDir dir("reebdex-limits");
  const std::string db = index_with_two_models(dir);
  Daemon daemon({"--db", db, "--listen", "127.0.0.1:0", "--simplify-above", kWhole},
                dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  httplib::Client client("127.0.0.1", daemon.port());
  client.set_read_timeout(120, 0);
  auto refused =
      client.Post("/v1/signatures?geometry=1&format=ply", large_mesh(), "application/octet-stream");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 422);
  EXPECT_EQ(error_code(refused), "geometry_too_large");
  const std::string message = body_json(refused)["error"]["message"];
  EXPECT_NE(message.find("1000000"), std::string::npos) << message;
  EXPECT_NE(message.find("without geometry=1"), std::string::npos) << message;
  // The analysis behind the refusal allocated about 1 GB; once answered it is given back (the
  // daemon used to keep it: 800 MB after one 1M-vertex request). It is given back after the
  // answer is sent, so the client may ask before that is done: allow it a few seconds.
  const auto answered = Clock::now();
  double resident = metric(daemon.port(), "process_resident_memory_bytes");
  while (resident >= 150e6 && seconds_since(answered) < 5) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    resident = metric(daemon.port(), "process_resident_memory_bytes");
  }
  EXPECT_LT(resident, 150e6);
  // Under the bound the geometry comes as before.
  auto small = client.Post("/v1/signatures?geometry=1&format=off", tosca_mesh("cat1"),
                           "application/octet-stream");
  ASSERT_TRUE(small);
  EXPECT_EQ(small->status, 200);
  EXPECT_TRUE(body_json(small).contains("geometry"));
  EXPECT_EQ(daemon.stop(), 0) << daemon.log();
}

// The connection loop (api/http_server.h, serving_client_gone) tells the analysis its client left.
TEST(AnalysisLimits, AnAnalysisWhoseClientHasGoneIsAbandonedWithinTwoSeconds) {
  TempDir dir("reebdex-limits");
  const std::string db = index_with_two_models(dir);
  Daemon daemon(
      {"--db", db, "--listen", "127.0.0.1:0", "--max-analyses", "1", "--simplify-above", kWhole},
      dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  const std::string cancelled = "reebdex_analyses_stopped_total{reason=\"cancelled\"}";
  ASSERT_EQ(metric(daemon.port(), cancelled), 0);

  const int fd = connect_to(daemon.port());
  ASSERT_GE(fd, 0);
  const std::string request =
      "POST /v1/signatures?format=ply HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
      "application/octet-stream\r\nContent-Length: " +
      std::to_string(large_mesh().size()) + "\r\n\r\n" + large_mesh();
  std::size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    ASSERT_GT(n, 0);
    sent += std::size_t(n);
  }
  // The body is read and the analysis under way (it takes seconds) before the client leaves.
  std::this_thread::sleep_for(std::chrono::seconds(1));
  ASSERT_EQ(metric(daemon.port(), cancelled), 0) << "cancelled before the client left";
  ::close(fd);
  const auto closed = Clock::now();
  while (metric(daemon.port(), cancelled) < 1 && seconds_since(closed) < 15)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const double seconds = seconds_since(closed);
  EXPECT_EQ(metric(daemon.port(), cancelled), 1) << "the analysis ran to its end\n" << daemon.log();
  EXPECT_LT(seconds, 2.0) << "the analysis went on after its client had gone";
  std::printf("analysis abandoned %.2f s after its client closed\n", seconds);
  // Its place is free: a search is answered at once.
  httplib::Client client("127.0.0.1", daemon.port());
  const auto search_start = Clock::now();
  auto search = client.Post("/v1/collections/limits/search?k=2&format=off", tosca_mesh("cat1"),
                            "application/octet-stream");
  ASSERT_TRUE(search);
  EXPECT_EQ(search->status, 200);
  EXPECT_LT(seconds_since(search_start), 2.0);
  EXPECT_EQ(daemon.stop(), 0) << daemon.log();
}

}  // namespace
