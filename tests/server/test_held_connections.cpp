// Connections that are held open and never finish a request (idle sockets, and "slowloris"
// clients that send one header byte at a time) must not keep a new search waiting: with 50 of
// them open, a search is still answered within 1 s, before and after the idle ones time out.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "support/command_run.h"
#include "support/daemon_process.h"
#include "support/http_testing.h"
#include "support/raw_http.h"

namespace {

using namespace reebdex::testing;
using Clock = std::chrono::steady_clock;

// Sends a request one byte every 200 ms from its own thread, never reaching the end of the
// headers, until stopped.
class SlowClient {
 public:
  explicit SlowClient(int port) : fd_(connect_to(port)) {
    thread_ = std::thread([this] {
      const std::string start = "GET /health HTTP/1.1\r\nHost: x\r\nX-Slow: ";
      ::send(fd_, start.data(), start.size(), MSG_NOSIGNAL);
      while (!stop_) {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        if (::send(fd_, "a", 1, MSG_NOSIGNAL) != 1) closed_by_server_ = true;
      }
    });
  }
  ~SlowClient() {
    stop_ = true;
    thread_.join();
    ::close(fd_);
  }
  bool connected() const { return fd_ >= 0; }
  bool closed_by_server() const { return closed_by_server_; }

 private:
  int fd_;
  std::atomic<bool> stop_{false}, closed_by_server_{false};
  std::thread thread_;
};

// Milliseconds from sending a search to its 200 answer; -1 when it fails.
double timed_search(int port, const std::string& query) {
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(30, 0);
  const auto t0 = Clock::now();
  auto r =
      client.Post("/v1/collections/held/search?k=3&format=off", query, "application/octet-stream");
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return r && r->status == 200 ? ms : -1;
}

TEST(HeldConnections, FiftyIdleOrSlowConnectionsDoNotDelayASearch) {
  TempDir dir("reebdex-held");
  const std::string meshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";
  ASSERT_EQ(run_reebdex("index --db " + dir.file("index.db") + " --collection held " + meshes +
                        "cat0.off " + meshes + "dog0.off " + meshes + "horse0.off")
                .exit_code,
            0);
  // Default --threads: the setting under test.
  Daemon daemon({"--db", dir.file("index.db"), "--listen", "127.0.0.1:0"}, dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  const std::string query = tosca_mesh("cat1");
  ASSERT_GT(timed_search(daemon.port(), query), 0) << daemon.log();  // warm

  std::vector<int> idle;
  for (int i = 0; i < 25; ++i) idle.push_back(connect_to(daemon.port()));
  std::vector<std::unique_ptr<SlowClient>> slow;
  for (int i = 0; i < 25; ++i) slow.push_back(std::make_unique<SlowClient>(daemon.port()));
  for (int fd : idle) ASSERT_GE(fd, 0);
  for (const auto& s : slow) ASSERT_TRUE(s->connected());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // all of them accepted

  const double held_ms = timed_search(daemon.port(), query);
  EXPECT_GT(held_ms, 0) << daemon.log();
  EXPECT_LT(held_ms, 1000) << "a search waited behind held connections";

  // Past the keep-alive timeout the idle sockets are closed; the slow ones are still held (their
  // heads have --read-timeout, 10 s, to end), and a search still gets through.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  const double later_ms = timed_search(daemon.port(), query);
  EXPECT_GT(later_ms, 0) << daemon.log();
  EXPECT_LT(later_ms, 1000);
  // The premise: the slow clients are still connected (waiting for their heads on the
  // connections' thread, api/waiting_connections.h, not on workers), the idle ones were let go.
  for (const auto& s : slow) EXPECT_FALSE(s->closed_by_server());
  for (int fd : idle) {
    char byte;
    EXPECT_EQ(::recv(fd, &byte, 1, MSG_DONTWAIT), 0) << "an idle connection is still open";
  }
  std::printf("search with 25 idle + 25 slow connections held: %.1f ms; 3 s later: %.1f ms\n",
              held_ms, later_ms);
  httplib::Client health("127.0.0.1", daemon.port());
  auto h = health.Get("/health");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->status, 200);
  for (int fd : idle) ::close(fd);
  slow.clear();
  EXPECT_EQ(daemon.stop(), 0) << daemon.log();
}

}  // namespace
