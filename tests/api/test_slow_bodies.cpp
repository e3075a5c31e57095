// Clients that hold workers without a key, or trickle their bodies (docs/api.md, Admission of
// connections): the real daemon on a loopback port, with few threads and small timeouts so that
// each case takes seconds. Keyless slow bodies get their refusal at once and cannot stop /health
// or a keyed request; a refused body is not read; a body slower than --min-body-rate is 408; deep
// or huge JSON bodies are refused without the daemon's memory growing.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "support/daemon_process.h"
#include "support/http_testing.h"
#include "support/raw_http.h"

namespace {

using namespace reebdex::testing;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

const std::string kAdminKey = "admin-key-for-slow-bodies-0123";
const std::string kSearchKey = "search-key-for-slow-bodies-456";

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// A daemon on a fresh index, with the admin key, the search key unless !search, and `extra`.
std::unique_ptr<Daemon> start_daemon(const TempDir& dir, std::vector<std::string> extra,
                                     bool keys = true, bool search = true) {
  std::vector<std::string> args = {"--db", dir.file("index.db"), "--listen", "127.0.0.1:0"};
  if (keys) {
    std::ofstream(dir.file("admin.key")) << kAdminKey << "\n";
    args.insert(args.end(), {"--admin-key-file", dir.file("admin.key")});
  }
  if (keys && search) {
    std::ofstream(dir.file("search.key")) << kSearchKey << "\n";
    args.insert(args.end(), {"--search-key-file", dir.file("search.key")});
  }
  args.insert(args.end(), extra.begin(), extra.end());
  auto daemon = std::make_unique<Daemon>(args, dir.file("daemon.log"));
  EXPECT_GT(daemon->port(), 0) << daemon->log();
  return daemon;
}

// A request whose head is sent whole and whose body then comes a byte every `gap`, from its own
// thread, until the server answers or closes, or the client is destroyed.
class TricklingClient {
 public:
  TricklingClient(int port, const std::string& head, milliseconds gap) : fd_(connect_to(port)) {
    ::send(fd_, head.data(), head.size(), MSG_NOSIGNAL);
    started_ = Clock::now();
    thread_ = std::thread([this, gap] {
      while (!stop_) {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, int(gap.count())) > 0) break;  // answered (or closed)
        if (::send(fd_, "a", 1, MSG_NOSIGNAL) != 1) break;
      }
      answer_ = read_response(fd_, milliseconds(stop_ ? 0 : 5000));
      answered_ms_ = ms_since(started_);
      done_ = true;
    });
  }
  ~TricklingClient() {
    stop_ = true;
    thread_.join();
    ::close(fd_);
  }
  bool done() const { return done_; }
  // Valid once done().
  const RawResponse& answer() const { return answer_; }
  double answered_ms() const { return answered_ms_; }

 private:
  int fd_;
  Clock::time_point started_;
  std::atomic<bool> stop_{false}, done_{false};
  RawResponse answer_;
  double answered_ms_ = 0;
  std::thread thread_;
};

std::string head_of(const std::string& request_line, const std::string& key,
                    std::size_t content_length) {
  std::string head = request_line + " HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  if (!key.empty()) head += "Authorization: Bearer " + key + "\r\n";
  return head + "Content-Type: application/octet-stream\r\nContent-Length: " +
         std::to_string(content_length) + "\r\n\r\n";
}

// Milliseconds to a 200 from GET /health on a new connection; -1 if none came within 5 s.
double health_ms(int port) {
  const auto t0 = Clock::now();
  const RawResponse r =
      raw_exchange(port, "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n", milliseconds(5000));
  return r.status == 200 ? ms_since(t0) : -1;
}

void wait_until_done(const std::vector<std::unique_ptr<TricklingClient>>& clients,
                     milliseconds limit) {
  const auto until = Clock::now() + limit;
  for (const auto& c : clients)
    while (!c->done() && Clock::now() < until) std::this_thread::sleep_for(milliseconds(20));
}

long status_kib(pid_t pid, const std::string& field) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind(field + ":", 0) == 0) return std::stol(line.substr(field.size() + 1));
  return -1;
}

// 130 keyless uploads trickling a byte every 200 ms, and 40 connections that never send, on a
// daemon of 8 threads: every upload is refused at once (401, or 503 past the keyless share) and
// closed, /health answers throughout, and a keyed search is served.
TEST(SlowBodies, KeylessTricklesCannotStopHealthOrAKeyedSearch) {
  TempDir dir("reebdex-slow");
  const std::string meshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";
  ASSERT_EQ(std::system((std::string(REEBDEX_BINARY) + " index --db " + dir.file("index.db") +
                         " --collection c " + meshes + "cat0.off " + meshes + "dog0.off" +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);
  auto daemon = start_daemon(dir, {"--threads", "8"});
  const int port = daemon->port();
  std::vector<int> silent;
  for (int i = 0; i < 40; ++i) silent.push_back(connect_to(port));
  std::vector<std::unique_ptr<TricklingClient>> uploads;
  for (int i = 0; i < 130; ++i)
    uploads.push_back(std::make_unique<TricklingClient>(
        port,
        head_of("PUT /v1/collections/c/models/m" + std::to_string(i) + "?format=off", "", 100'000),
        milliseconds(200)));
  double worst_health = 0;
  for (int i = 0; i < 5; ++i) {
    const double ms = health_ms(port);
    ASSERT_GT(ms, 0) << "/health did not answer\n" << daemon->log();
    worst_health = std::max(worst_health, ms);
    std::this_thread::sleep_for(milliseconds(100));
  }
  EXPECT_LT(worst_health, 1000);

  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(30, 0);
  const auto t0 = Clock::now();
  auto search = client.Post("/v1/collections/c/search?k=1&format=off", bearer(kSearchKey),
                            tosca_mesh("cat1"), "application/octet-stream");
  const double search_ms = ms_since(t0);
  ASSERT_TRUE(search);
  EXPECT_EQ(search->status, 200) << search->body;

  wait_until_done(uploads, milliseconds(5000));
  int refused = 0, busy = 0;
  double slowest = 0;
  for (const auto& u : uploads) {
    ASSERT_TRUE(u->done()) << "an upload without a key is still held";
    refused += u->answer().status == 401;
    busy += u->answer().status == 503;
    slowest = std::max(slowest, u->answered_ms());
  }
  EXPECT_EQ(refused + busy, 130);
  EXPECT_LT(slowest, 3000) << "a refusal waited for the body";
  std::printf(
      "130 keyless trickling uploads + 40 silent connections, 8 threads: %d answered 401, "
      "%d 503, the last after %.0f ms; /health at worst %.1f ms; a keyed search %.0f ms\n",
      refused, busy, slowest, worst_health, search_ms);
  for (int fd : silent) ::close(fd);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

// The 401 of an upload without a key comes before any of its body is sent, and the connection
// is closed after it.
TEST(SlowBodies, ARefusedBodyIsNotRead) {
  TempDir dir("reebdex-slow");
  auto daemon = start_daemon(dir, {"--threads", "4"});
  const int fd = connect_to(daemon->port());
  const std::string head = head_of("PUT /v1/collections/c/models/m?format=off", "", 50'000'000);
  ::send(fd, head.data(), head.size(), MSG_NOSIGNAL);
  const auto t0 = Clock::now();
  const RawResponse r = read_response(fd, milliseconds(3000));
  EXPECT_EQ(r.status, 401) << r.head;
  EXPECT_NE(r.body.find("unauthorized"), std::string::npos) << r.body;
  EXPECT_LT(ms_since(t0), 1000);
  // Closed: no request more is read on it.
  pollfd p{fd, POLLIN, 0};
  ASSERT_GT(::poll(&p, 1, 2000), 0);
  char byte;
  EXPECT_EQ(::recv(fd, &byte, 1, MSG_DONTWAIT), 0);
  ::close(fd);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

// Past the keyless share, on a daemon whose reads are public (no search key): two keyless
// searches trickle their bodies and hold the share, the others are 503 at once, and a keyed
// request still goes through. The two are cut by the minimum rate: 408 after about
// --read-timeout (1 s) plus their bytes at --min-body-rate.
TEST(SlowBodies, KeylessRequestsHoldOnlyTheirShare) {
  TempDir dir("reebdex-slow");
  auto daemon = start_daemon(dir,
                             {"--threads", "8", "--unauthenticated-threads", "2", "--read-timeout",
                              "1", "--min-body-rate", "1k"},
                             true, /*search=*/false);
  const int port = daemon->port();
  httplib::Client client("127.0.0.1", port);
  auto created =
      client.Post("/v1/collections", bearer(kAdminKey), R"({"name": "c"})", "application/json");
  ASSERT_TRUE(created);
  ASSERT_EQ(created->status, 201);
  std::vector<std::unique_ptr<TricklingClient>> searches;
  for (int i = 0; i < 2; ++i) {
    searches.push_back(std::make_unique<TricklingClient>(
        port, head_of("POST /v1/collections/c/search?format=off", "", 100'000), milliseconds(100)));
  }
  std::this_thread::sleep_for(milliseconds(300));  // both hold their workers
  std::vector<std::unique_ptr<TricklingClient>> more;
  for (int i = 0; i < 6; ++i)
    more.push_back(std::make_unique<TricklingClient>(
        port, head_of("POST /v1/collections/c/search?format=off", "", 100'000), milliseconds(100)));
  wait_until_done(more, milliseconds(2000));
  for (const auto& m : more) {
    ASSERT_TRUE(m->done());
    EXPECT_EQ(m->answer().status, 503) << m->answer().head;
    EXPECT_NE(m->answer().body.find("unauthenticated_busy"), std::string::npos);
    EXPECT_LT(m->answered_ms(), 1000);  // at once, not after the 408 of the two
  }
  auto keyed = client.Get("/v1/collections", bearer(kAdminKey));
  ASSERT_TRUE(keyed);
  EXPECT_EQ(keyed->status, 200);
  EXPECT_GT(health_ms(port), 0);
  // A refusal for the key needs no worker: with the share held, a keyless write is still told
  // 401, not 503 (a keyless client asking in turn had found its share held by its previous
  // refusal's worker, and got 503).
  for (int i = 0; i < 3; ++i) {
    auto anonymous = client.Post("/v1/collections", R"({"name": "d"})", "application/json");
    ASSERT_TRUE(anonymous);
    EXPECT_EQ(anonymous->status, 401) << anonymous->body;
    EXPECT_EQ(anonymous->get_header_value("WWW-Authenticate"), "Bearer");
  }

  wait_until_done(searches, milliseconds(5000));
  for (const auto& s : searches) {
    ASSERT_TRUE(s->done());
    EXPECT_EQ(s->answer().status, 408) << s->answer().head << s->answer().body;
    EXPECT_NE(s->answer().body.find("request_timeout"), std::string::npos);
    // 10 bytes a second against 1 KiB: cut just after the 1 s of grace.
    EXPECT_GT(s->answered_ms(), 900);
    EXPECT_LT(s->answered_ms(), 3000);
  }
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

// A body under the minimum rate is 408 within the time the rate allows, on a daemon without
// keys too (all its clients are keyed then, and the rate still holds); one above it is read.
TEST(SlowBodies, ABodyUnderTheMinimumRateIsTimedOut) {
  TempDir dir("reebdex-slow");
  auto daemon =
      start_daemon(dir, {"--threads", "4", "--read-timeout", "1", "--min-body-rate", "2k"}, false);
  const int port = daemon->port();
  // 1,000 bytes a second against 2 KiB: by t s, (t - 1) x 2,048 bytes are due, so the body
  // falls behind at about 2 s.
  auto send_paced = [&](std::size_t total, std::size_t chunk, milliseconds gap) {
    const int fd = connect_to(port);
    const std::string head = head_of("POST /v1/collections", "", total);
    ::send(fd, head.data(), head.size(), MSG_NOSIGNAL);
    const auto t0 = Clock::now();
    RawResponse r;
    for (std::size_t sent = 0; sent < total; sent += chunk) {
      pollfd p{fd, POLLIN, 0};
      if (::poll(&p, 1, int(gap.count())) > 0) break;
      const std::string piece(std::min(chunk, total - sent), 'x');
      if (::send(fd, piece.data(), piece.size(), MSG_NOSIGNAL) <= 0) break;
    }
    r = read_response(fd, milliseconds(5000));
    ::close(fd);
    return std::make_pair(r, ms_since(t0));
  };
  const auto [slow, slow_ms] = send_paced(100'000, 200, milliseconds(200));
  EXPECT_EQ(slow.status, 408) << slow.head << slow.body;
  EXPECT_NE(slow.body.find("min-body-rate"), std::string::npos) << slow.body;
  EXPECT_GT(slow_ms, 1500);
  EXPECT_LT(slow_ms, 4000);
  // 4,000 bytes a second for 3 s: above the rate, read whole (then refused as invalid JSON).
  const auto [fast, fast_ms] = send_paced(12'000, 400, milliseconds(100));
  EXPECT_EQ(fast.status, 400) << fast.body;
  EXPECT_GT(fast_ms, 2500);
  std::printf("1,000 B/s body cut after %.0f ms (408); 4,000 B/s body read in %.0f ms (%d)\n",
              slow_ms, fast_ms, fast.status);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

// Deep and huge JSON bodies on every JSON route: 400 invalid_json for nesting past 64 (before a
// parse), 413 past 1 MiB, and the daemon's peak memory stays where it was.
TEST(SlowBodies, DeepOrHugeJsonBodiesAreRefusedWithoutMemory) {
  TempDir dir("reebdex-slow");
  auto daemon = start_daemon(dir, {"--threads", "4"});
  httplib::Client client("127.0.0.1", daemon->port());
  client.set_read_timeout(30, 0);
  client.set_write_timeout(30, 0);
  auto warm = client.Get("/v1/collections", bearer(kAdminKey));
  ASSERT_TRUE(warm);
  const long peak_before = status_kib(daemon->pid(), "VmHWM");
  ASSERT_GT(peak_before, 0);

  const std::string deep(1'000'000, '[');
  const std::string eight_mib_deep(8 << 20, '[');
  std::string many;
  while (many.size() < (8u << 20)) many += "[0,";
  std::string keys = "{";
  while (keys.size() < (8u << 20)) keys += "\"a\":";
  for (const auto& [method, path] :
       std::vector<std::pair<std::string, std::string>>{{"POST", "/v1/collections"},
                                                        {"PATCH", "/v1/collections/c"},
                                                        {"PUT", "/v1/aliases/a"},
                                                        {"PATCH", "/v1/collections/c/models/m"}}) {
    for (const auto& [body, status, code] : std::vector<std::tuple<std::string, int, std::string>>{
             {deep, 400, "invalid_json"},
             {eight_mib_deep, 413, "body_too_large"},
             {many, 413, "body_too_large"},
             {keys, 413, "body_too_large"}}) {
      httplib::Request req;
      req.method = method;
      req.path = path;
      req.headers = bearer(kAdminKey);
      req.set_header("Content-Type", "application/json");
      req.body = body;
      auto r = client.send(req);
      ASSERT_TRUE(r) << method << " " << path;
      EXPECT_EQ(r->status, status) << method << " " << path << ": " << r->body;
      // A payload's own depth limit, 32, comes first.
      const bool payload = path.find("/models/") != std::string::npos;
      const std::string expected = payload && status == 400 ? "invalid_payload" : code;
      EXPECT_EQ(error_code(r), expected) << method << " " << path;
      if (status == 400) {
        EXPECT_NE(r->body.find(payload ? "32" : "64"), std::string::npos) << r->body;
      }
    }
  }
  const long peak_after = status_kib(daemon->pid(), "VmHWM");
  std::printf("peak memory before 16 deep or huge JSON bodies: %ld KiB, after: %ld KiB\n",
              peak_before, peak_after);
  EXPECT_LT(peak_after - peak_before, 64 * 1024) << "the daemon grew by more than 64 MiB";
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

// A kept-alive connection left idle between requests waits without a worker: on a daemon of one
// thread, another client is served at once.
TEST(SlowBodies, AnIdleKeptAliveConnectionHoldsNoWorker) {
  TempDir dir("reebdex-slow");
  auto daemon = start_daemon(
      dir, {"--threads", "1", "--keep-alive-requests", "10", "--keep-alive-timeout", "20"});
  const int idle = connect_to(daemon->port());
  const std::string request =
      "GET /v1/collections HTTP/1.1\r\nHost: 127.0.0.1\r\n"
      "Authorization: Bearer " +
      kAdminKey + "\r\n\r\n";
  ::send(idle, request.data(), request.size(), MSG_NOSIGNAL);
  const RawResponse first = read_response(idle, milliseconds(3000));
  ASSERT_EQ(first.status, 200) << first.head;
  EXPECT_EQ(first.head.find("Connection: close"), std::string::npos) << first.head;
  const auto t0 = Clock::now();
  const RawResponse other = raw_exchange(daemon->port(), request, milliseconds(5000));
  EXPECT_EQ(other.status, 200);
  EXPECT_LT(ms_since(t0), 1000) << "a request waited behind an idle kept-alive connection";
  // The idle connection is still served afterwards.
  ::send(idle, request.data(), request.size(), MSG_NOSIGNAL);
  EXPECT_EQ(read_response(idle, milliseconds(3000)).status, 200);
  ::close(idle);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

// Requests that have a worker's class but find them all busy wait for one, as many as the workers
// at most: the rest are 503 workers_busy at once. Each waiting request holds a descriptor, and
// 1,000 held heads on a daemon without keys had used them all, /health unable to connect.
TEST(SlowBodies, KeyedRequestsPastTheQueueAreRefusedAtOnce) {
  TempDir dir("reebdex-slow");
  auto daemon = start_daemon(dir, {"--threads", "2", "--read-timeout", "3"}, false);
  const std::string head = head_of("POST /v1/collections/c/search", "", 100'000);
  std::vector<int> held;
  for (int i = 0; i < 24; ++i) {
    held.push_back(connect_to(daemon->port()));
    ::send(held.back(), head.data(), head.size(), MSG_NOSIGNAL);
  }
  std::this_thread::sleep_for(milliseconds(1000));  // the refusals are sent at once
  int busy = 0;
  for (const int fd : held) {
    const RawResponse r = read_response(fd, milliseconds(50));
    busy += r.status == 503 && r.body.find("workers_busy") != std::string::npos;
  }
  // 2 served, 2 waiting (a refused one's worker may free a place while the others come).
  EXPECT_GE(busy, 18) << daemon->log();
  EXPECT_GE(health_ms(daemon->port()), 0);
  for (const int fd : held) ::close(fd);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

// SIGTERM while connections wait on the connections' thread (silent, half a head, idle after an
// answer) and a keyed upload is in flight: the daemon closes the waiting ones, finishes the
// upload's request (408 here, its body stopped) and exits 0 with its index closed.
TEST(SlowBodies, SigtermWithConnectionsWaitingStopsCleanly) {
  TempDir dir("reebdex-slow");
  auto daemon = start_daemon(dir, {"--threads", "4", "--read-timeout", "2", "--keep-alive-requests",
                                   "5", "--keep-alive-timeout", "20"});
  httplib::Client client("127.0.0.1", daemon->port());
  ASSERT_TRUE(
      client.Post("/v1/collections", bearer(kAdminKey), R"({"name": "c"})", "application/json"));
  std::vector<int> waiting;
  for (int i = 0; i < 30; ++i) waiting.push_back(connect_to(daemon->port()));
  for (int i = 0; i < 10; ++i) {
    waiting.push_back(connect_to(daemon->port()));
    ::send(waiting.back(), "GET /health HTTP/1.1\r\nX: ", 26, MSG_NOSIGNAL);
  }
  const int kept = connect_to(daemon->port());
  const std::string health = "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  ::send(kept, health.data(), health.size(), MSG_NOSIGNAL);
  ASSERT_EQ(read_response(kept, milliseconds(3000)).status, 200);
  const int upload = connect_to(daemon->port());
  const std::string head = head_of("PUT /v1/collections/c/models/m", kAdminKey, 100'000);
  ::send(upload, head.data(), head.size(), MSG_NOSIGNAL);
  std::this_thread::sleep_for(milliseconds(300));
  const auto t0 = Clock::now();
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
  EXPECT_LT(ms_since(t0), 6000) << daemon->log();
  EXPECT_NE(daemon->log().find("reebdex serve: stopped"), std::string::npos) << daemon->log();
  EXPECT_EQ(read_response(upload, milliseconds(1000)).status, 408);
  for (const int fd : waiting) EXPECT_EQ(read_response(fd, milliseconds(100)).status, 0);
  for (const int fd : waiting) ::close(fd);
  ::close(kept);
  ::close(upload);
}

}  // namespace
