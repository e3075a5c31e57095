// Issue 10 against the real daemon on a loopback port: request heads that amplify, bloat, stall
// or smuggle (items 3, 4, 7), cross-site writes and DNS rebinding against the keyless daemon
// (item 6), and the smaller defects of item 7 (concurrent first PUTs, repeated fields, stale
// snapshot copies, the web root). Each test names its item; each sends what an attacker sends,
// over a raw socket where cpp-httplib's client would not send it.
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "core/mesh/mesh_writing.h"
#include "support/http_testing.h"
#include "support/index_fingerprint.h"
#include "support/raw_http.h"
#include "support/shapes.h"

namespace {

using nlohmann::json;
using reebdex::testing::connect_to;
using reebdex::testing::Daemon;
using reebdex::testing::raw_exchange;
using reebdex::testing::RawResponse;
using reebdex::testing::read_response;
using reebdex::testing::TempDir;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kAdmin = "hostile-admin-key-0c4f2a";

std::string capsule_off() {
  return reebdex::off_text(reebdex::shapes::limb(0, 16));
}

std::string error_code(const std::string& body) {
  const json j = json::parse(body, nullptr, false);
  return j.is_object() && j.contains("error") ? std::string(j["error"]["code"]) : "(" + body + ")";
}

std::string header_value(const std::string& head, const std::string& name) {
  const std::regex pattern("\r\n" + name + ": ([^\r]*)", std::regex::icase);
  std::smatch m;
  return std::regex_search(head, m, pattern) ? m[1].str() : std::string();
}

double resident_mb(int port) {
  httplib::Client client("127.0.0.1", port);
  auto r = client.Get("/metrics");
  std::smatch m;
  static const std::regex kRss(R"(process_resident_memory_bytes (\d+))");
  if (!r || !std::regex_search(r->body, m, kRss)) return -1;
  return std::stod(m[1]) / (1 << 20);
}

// A daemon with an admin key, a collection "c" and one model "m".
class HostileRequests : public ::testing::Test {
 protected:
  void SetUp() override {
    daemon_ = std::make_unique<Daemon>(
        std::vector<std::string>{"--db", dir_.file("index.db"), "--listen", "127.0.0.1:0",
                                 "--read-timeout", "2"},
        dir_.file("daemon.log"), std::vector<std::string>{"REEBDEX_ADMIN_KEY=" + kAdmin});
    ASSERT_GT(daemon_->port(), 0) << daemon_->log();
    auto client = this->client();
    ASSERT_EQ(client.Post("/v1/collections", auth(), R"({"name":"c"})", "application/json")->status,
              201);
    mesh_ = capsule_off();
    auto put = client.Put("/v1/collections/c/models/m?format=off", auth(), mesh_, "model/off");
    ASSERT_TRUE(put && put->status == 201) << (put ? put->body : "no answer");
  }

  httplib::Client client() const {
    httplib::Client c("127.0.0.1", daemon_->port());
    c.set_read_timeout(30, 0);
    return c;
  }
  static httplib::Headers auth() { return reebdex::testing::bearer(kAdmin); }
  json fingerprint() const {
    auto c = client();
    return reebdex::testing::index_fingerprint(c, auth());
  }
  bool healthy() const {
    auto r = client().Get("/health");
    return r && r->status == 200;
  }
  RawResponse send(const std::string& request, std::chrono::milliseconds timeout = 10s) const {
    return raw_exchange(daemon_->port(), request, timeout);
  }

  TempDir dir_;
  std::unique_ptr<Daemon> daemon_;
  std::string mesh_;
};

// Item 3: 2,700 ranges of "0-" sent 2,700 copies of the mesh; a single range answered 200 with a
// partial body; 416 had no JSON body. Range is now ignored everywhere: the whole body, once.
TEST_F(HostileRequests, Item3RangeIsIgnoredEverywhere) {
  std::string ranges = "bytes=0-";
  for (int i = 0; i < 2700; ++i) ranges += ",0-";
  const std::string auth_line = "Authorization: Bearer " + kAdmin + "\r\n";
  for (const std::string& range : {ranges, std::string("bytes=0-9"), std::string("bytes=99999999-"),
                                   std::string("bytes=-5")}) {
    SCOPED_TRACE(range.substr(0, 20));
    const RawResponse r =
        send("GET /v1/collections/c/models/m/mesh HTTP/1.1\r\nHost: 127.0.0.1\r\n" + auth_line +
             "Range: " + range + "\r\nConnection: close\r\n\r\n");
    EXPECT_EQ(r.status, 200) << r.head;
    EXPECT_EQ(r.body, mesh_);
    EXPECT_EQ(header_value(r.head, "Content-Range"), "");
    EXPECT_EQ(header_value(r.head, "Accept-Ranges"), "");
  }
}

// Item 4: a million headers were kept (+240 MB) before any key was checked. Now the 101st field
// or the 32 KiB-th byte ends the request with 431 and its JSON error, and memory stays put.
TEST_F(HostileRequests, Item4HeaderFloodIs431AndCostsNoMemory) {
  const double before = resident_mb(daemon_->port());
  for (int round = 0; round < 3; ++round) {
    const int fd = connect_to(daemon_->port());
    ASSERT_GE(fd, 0);
    std::string chunk;
    for (int i = 0; i < 1000; ++i) chunk += "X-Flood-" + std::to_string(i) + ": v\r\n";
    ::send(fd, "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n", 39, MSG_NOSIGNAL);
    for (int i = 0; i < 1000; ++i)  // 1,000,000 fields, unless the daemon hangs up first
      if (::send(fd, chunk.data(), chunk.size(), MSG_NOSIGNAL) < 0) break;
    const RawResponse r = read_response(fd, 10s);
    ::close(fd);
    EXPECT_EQ(r.status, 431) << r.head;
    EXPECT_EQ(error_code(r.body), "headers_too_large");
  }
  std::string many = "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  for (int i = 0; i < 101; ++i) many += "X-" + std::to_string(i) + ": v\r\n";
  EXPECT_EQ(send(many + "\r\n").status, 431);
  const std::string big =
      "GET /health HTTP/1.1\r\nHost: 127.0.0.1\r\nCookie: " + std::string(40 << 10, 'c') +
      "\r\n\r\n";
  EXPECT_EQ(send(big).status, 431);
  EXPECT_TRUE(healthy());
  const double after = resident_mb(daemon_->port());
  EXPECT_LT(after - before, 20.0) << before << " MB -> " << after << " MB";
}

// Item 7: Content-Length with Transfer-Encoding, or two different Content-Lengths, were read by
// "first wins"; "gzip, chunked" hung until the client gave up. All are answered at once.
TEST_F(HostileRequests, Item7AmbiguousFramingIsRefusedAtOnce) {
  const json before = fingerprint();
  const std::string start =
      "POST /v1/collections/c/models?id=smuggled&format=off HTTP/1.1\r\n"
      "Host: 127.0.0.1\r\nAuthorization: Bearer " +
      kAdmin + "\r\n";
  struct Row {
    std::string fields;
    int status;
    std::string code;
  };
  const std::string n = std::to_string(mesh_.size());
  for (const Row& row : std::vector<Row>{
           {"Content-Length: " + n + "\r\nContent-Length: 4\r\n", 400, "bad_request"},
           {"Content-Length: " + n + "\r\nTransfer-Encoding: chunked\r\n", 400, "bad_request"},
           {"Transfer-Encoding: chunked\r\nContent-Length: " + n + "\r\n", 400, "bad_request"},
           {"Transfer-Encoding: gzip, chunked\r\n", 501, "transfer_encoding_unsupported"},
           {"Transfer-Encoding: gzip\r\n", 400, "bad_request"},
       }) {
    SCOPED_TRACE(row.fields);
    const auto t0 = std::chrono::steady_clock::now();
    const RawResponse r = send(start + row.fields + "\r\n" + mesh_, 5s);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, 3s);
    EXPECT_EQ(r.status, row.status) << r.head;
    EXPECT_EQ(error_code(r.body), row.code);
  }
  EXPECT_EQ(fingerprint(), before);
  EXPECT_TRUE(healthy());
}

// Item 7: TRACE and lower-case methods were 400 "malformed"; they are 405 with Allow, as any
// method a path is not served with.
TEST_F(HostileRequests, Item7UnservedMethodsAre405WithAllow) {
  for (const char* method : {"TRACE", "get", "PROPFIND"}) {
    SCOPED_TRACE(method);
    const RawResponse r =
        send(std::string(method) + " /v1/collections/c HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
    EXPECT_EQ(r.status, 405) << r.head;
    EXPECT_EQ(error_code(r.body), "method_not_allowed");
    EXPECT_EQ(header_value(r.head, "Allow"), "GET, PATCH, DELETE");
  }
  const RawResponse unknown = send("TRACE /nowhere HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  EXPECT_EQ(unknown.status, 404);
  EXPECT_EQ(error_code(unknown.body), "not_found");
}

// A refusal made from the head (here a repeated Host, a TRACE-like method, a NUL) answers HEAD
// with its status and Content-Length but no body: one would be read as the start of the next
// answer by a client that pipelines.
TEST_F(HostileRequests, ARefusedHeadRequestIsAnsweredWithoutABody) {
  for (const char* extra : {"Host: 127.0.0.1\r\n", ""}) {
    const std::string target = *extra ? "/v1/collections" : "/v1/collections%00";
    const RawResponse r =
        send("HEAD " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + extra + "\r\n");
    EXPECT_EQ(r.status, 400) << r.head;
    EXPECT_NE(header_value(r.head, "Content-Length"), "") << r.head;
    EXPECT_EQ(r.body, "") << r.head;
  }
}

// Item 7: "/web/index.html%00.js" served index.html.
TEST_F(HostileRequests, Item7NulInAPathIs400) {
  for (const char* target : {"/web/index.html%00.js", "/%00", "/v1/collections/c%00x"}) {
    const RawResponse r =
        send(std::string("GET ") + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
    EXPECT_EQ(r.status, 400) << target;
    EXPECT_EQ(error_code(r.body), "invalid_path") << target;
  }
}

// The head must arrive within the read timeout (2 s here), however slowly it is sent: a
// client sending a byte a second held its worker for as long as it liked.
TEST_F(HostileRequests, ASlowHeadIsCutOffWithItsTimeout) {
  const int fd = connect_to(daemon_->port());
  ASSERT_GE(fd, 0);
  const auto t0 = std::chrono::steady_clock::now();
  ::send(fd, "GET /health HTTP/1.1\r\n", 22, MSG_NOSIGNAL);
  RawResponse r;
  // A byte every 0.4 s for 1.6 s, then silence: no byte is sent near the 2 s cut-off, where it
  // could meet the daemon's close and have the kernel reset the connection over the 408.
  for (int i = 0; i < 4 && r.status == 0; ++i) {
    ::send(fd, "X", 1, MSG_NOSIGNAL);
    r = read_response(fd, 400ms);
  }
  if (r.status == 0) r = read_response(fd, 4s);
  ::close(fd);
  EXPECT_EQ(r.status, 408);
  EXPECT_EQ(error_code(r.body), "request_timeout");
  // Cut off 2 s after the head began, not 2 s after its last byte (3.6 s).
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 3s);
}

// Found by review: on a kept-alive connection, a request refused before its body was read (a
// foreign Origin, a missing key, a body too large, cpp-httplib's own 414) left that body to be
// served as the next request, past every check made on the first; and cpp-httplib reads no body
// on GET or HEAD, so one there was the next request too. Such connections now close.
TEST(HostileKeepAlive, AnUnreadBodyIsNeverServedAsARequest) {
  TempDir dir;
  Daemon daemon(
      {"--db", dir.file("index.db"), "--listen", "127.0.0.1:0", "--keep-alive-requests", "10"},
      dir.file("daemon.log"), {"REEBDEX_ADMIN_KEY=" + kAdmin});
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  const std::string key = "Authorization: Bearer " + kAdmin + "\r\n";
  auto inner = [&](const std::string& name) {
    const std::string body = "{\"name\":\"" + name + "\"}";
    return "POST /v1/collections HTTP/1.1\r\nHost: 127.0.0.1\r\n" + key +
           "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  };
  struct Row {
    std::string name, outer_head;
  };
  const std::string length_of = "Content-Length: ";
  const std::vector<Row> rows = {
      {"foreign", "POST /v1/collections HTTP/1.1\r\nHost: 127.0.0.1\r\n" + key +
                      "Origin: http://evil.example\r\nContent-Type: text/plain\r\n"},
      {"nokey", "POST /v1/collections HTTP/1.1\r\nHost: 127.0.0.1\r\n"},
      {"badjson", "POST /v1/collections HTTP/1.1\r\nHost: 127.0.0.1\r\n" + key},
      {"repeated",
       "POST /v1/collections/none/models?id=a&id=b HTTP/1.1\r\nHost: 127.0.0.1\r\n" + key},
  };
  for (const Row& row : rows) {
    SCOPED_TRACE(row.name);
    const std::string smuggled = inner("smuggled-" + row.name);
    const std::string body = row.name == "badjson" ? "{" + smuggled : smuggled;
    const int fd = connect_to(daemon.port());
    const std::string request =
        row.outer_head + length_of + std::to_string(body.size()) + "\r\n\r\n" + body;
    ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    const RawResponse first = read_response(fd, 5s);
    const RawResponse second = read_response(fd, 1s);
    ::close(fd);
    EXPECT_GE(first.status, 400) << first.head;
    EXPECT_EQ(second.status, 0) << second.head << second.body;
  }
  const std::string head_with_body =
      "HEAD /health HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Length: " +
      std::to_string(inner("via-head").size()) + "\r\n\r\n" + inner("via-head");
  const RawResponse head = raw_exchange(daemon.port(), head_with_body, 3s);
  EXPECT_EQ(head.status, 400);
  httplib::Client client("127.0.0.1", daemon.port());
  auto list = client.Get("/v1/collections", reebdex::testing::bearer(kAdmin));
  ASSERT_TRUE(list);
  EXPECT_EQ(list->body, R"({"collections":[]})");
  // Requests that were read whole keep the connection: two on one socket, both answered.
  const int fd = connect_to(daemon.port());
  const std::string two = inner("kept-1") + inner("kept-2");
  ::send(fd, two.data(), two.size(), MSG_NOSIGNAL);
  EXPECT_EQ(read_response(fd, 5s).status, 201);
  EXPECT_EQ(read_response(fd, 5s).status, 201);
  ::close(fd);
}

// Item 7: concurrent PUTs of one new id all answered 201; exactly one created it.
TEST_F(HostileRequests, Item7ConcurrentFirstPutsGetExactlyOne201) {
  for (int round = 0; round < 3; ++round) {
    const std::string target =
        "/v1/collections/c/models/race" + std::to_string(round) + "?format=off";
    std::vector<int> statuses(6, 0);
    std::vector<std::thread> writers;
    for (std::size_t i = 0; i < statuses.size(); ++i)
      writers.emplace_back([&, i] {
        auto r = client().Put(target, auth(), mesh_, "model/off");
        statuses[i] = r ? r->status : -1;
      });
    for (auto& t : writers) t.join();
    EXPECT_EQ(std::count(statuses.begin(), statuses.end(), 201), 1) << round;
    EXPECT_EQ(std::count(statuses.begin(), statuses.end(), 200), 5) << round;
  }
}

// Item 7: two "mesh" parts were stored as one file, two "id" parts as the id "firstsecond".
TEST_F(HostileRequests, Item7RepeatedFieldsAre400) {
  const json before = fingerprint();
  const std::string second = reebdex::off_text(reebdex::shapes::icosphere(2, 1.0));
  const httplib::MultipartFormDataItems twice_mesh = {{"mesh", mesh_, "a.off", "model/off"},
                                                      {"mesh", second, "b.off", "model/off"}};
  const httplib::MultipartFormDataItems twice_id = {
      {"id", "first", "", ""}, {"id", "second", "", ""}, {"mesh", mesh_, "a.off", "model/off"}};
  for (const auto* items : {&twice_mesh, &twice_id}) {
    auto r = client().Post("/v1/collections/c/models", auth(), *items);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << r->body;
    EXPECT_EQ(reebdex::testing::error_code(r), "bad_request");
  }
  auto r =
      client().Post("/v1/collections/c/models?id=a&id=b&format=off", auth(), mesh_, "model/off");
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(reebdex::testing::error_code(r), "invalid_parameter");
  EXPECT_EQ(fingerprint(), before);
}

// Item 7: a daemon killed during POST /v1/snapshot left .reebdex-snapshot-* beside the index
// for ever. The next daemon removes its index's copies once it holds the index's lock (whatever
// their pid: in a container the daemon is pid 1 each time), and the old-style copies of processes
// that no longer run; another index's copies and a live process's old-style ones are kept.
TEST(HostileStart, Item7StaleSnapshotCopiesAreRemovedAtStart) {
  TempDir dir;
  pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string live = std::to_string(::getpid());
  const std::vector<std::string> stale = {
      ".reebdex-snapshot-index.db.1-0.sqlite3", ".reebdex-snapshot-index.db." + live + "-7.sqlite3",
      ".reebdex-snapshot-index.db.1-0.sqlite3-journal",
      ".reebdex-snapshot-" + std::to_string(dead) + "-0.sqlite3",
      ".reebdex-snapshot-" + std::to_string(dead) + "-0.sqlite3-journal"};
  const std::vector<std::string> kept = {".reebdex-snapshot-" + live + "-3.sqlite3",
                                         ".reebdex-snapshot-other.db.1-0.sqlite3",
                                         ".reebdex-snapshot-notes.txt"};
  for (const auto* names : {&stale, &kept})
    for (const std::string& name : *names) std::ofstream(dir.file(name)) << "partial";
  Daemon daemon({"--db", dir.file("index.db"), "--listen", "127.0.0.1:0"}, dir.file("daemon.log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  for (const std::string& name : stale) EXPECT_FALSE(fs::exists(dir.file(name))) << name;
  for (const std::string& name : kept) EXPECT_TRUE(fs::exists(dir.file(name))) << name;
  EXPECT_NE(daemon.log().find("removed 5 snapshot copies"), std::string::npos) << daemon.log();
  // The copies it writes itself are named after its index, and none is left after a snapshot.
  httplib::Client client("127.0.0.1", daemon.port());
  auto copy = client.Post("/v1/snapshot");
  ASSERT_TRUE(copy);
  EXPECT_EQ(copy->status, 200);
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_FALSE(entry.path().filename().string().starts_with(".reebdex-snapshot-index.db."))
        << entry.path();
}

// Item 7: a symbolic link in the web root was followed out of it, and the not-built error named
// the server's absolute path.
TEST(HostileStart, Item7WebRootKeepsItsFilesAndItsPath) {
  TempDir dir;
  const fs::path web = dir.path() / "web";
  fs::create_directories(web);
  std::ofstream(dir.file("secret.txt")) << "outside the web root";
  fs::create_symlink(dir.file("secret.txt"), web / "app.js");
  {
    Daemon daemon(
        {"--db", dir.file("index.db"), "--listen", "127.0.0.1:0", "--web-root", web.string()},
        dir.file("daemon.log"));
    httplib::Client client("127.0.0.1", daemon.port());
    auto r = client.Get("/");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 404);
    EXPECT_EQ(reebdex::testing::error_code(r), "web_page_not_built");
    EXPECT_EQ(r->body.find(dir.path().string()), std::string::npos) << r->body;
  }
  std::ofstream(web / "index.html") << "<!doctype html><title>t</title>";
  Daemon daemon(
      {"--db", dir.file("index.db"), "--listen", "127.0.0.1:0", "--web-root", web.string()},
      dir.file("daemon.log"));
  httplib::Client client("127.0.0.1", daemon.port());
  EXPECT_EQ(client.Get("/")->status, 200);
  auto linked = client.Get("/web/app.js");
  ASSERT_TRUE(linked);
  EXPECT_EQ(linked->status, 404);
  EXPECT_EQ(linked->body.find("outside"), std::string::npos);
}

}  // namespace
