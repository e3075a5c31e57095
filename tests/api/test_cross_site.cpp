// Issue 10, item 6: the keyless loopback daemon of the quick start against a browser. A page of
// any site could POST to it (text/plain needs no preflight) and plant models; a name rebound to
// 127.0.0.1 (DNS rebinding) made its requests look local. Now: without keys only loopback Host
// names are served, writes from foreign origins are refused, and --cors-origin opens the API to
// one named origin, preflight included.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/http_testing.h"
#include "support/index_fingerprint.h"
#include "support/raw_http.h"

namespace {

using reebdex::testing::Daemon;
using reebdex::testing::raw_exchange;
using reebdex::testing::RawResponse;
using reebdex::testing::TempDir;

std::string code_of(const RawResponse& r) {
  const auto j = nlohmann::json::parse(r.body, nullptr, false);
  return j.is_object() && j.contains("error") ? std::string(j["error"]["code"]) : r.body;
}

// A POST as a foreign page's form or fetch sends it: text/plain, with its Origin.
std::string cross_site_post(const std::string& host, const std::string& origin) {
  const std::string body = R"({"name":"planted"})";
  return "POST /v1/collections HTTP/1.1\r\nHost: " + host + "\r\nOrigin: " + origin +
         "\r\nContent-Type: text/plain\r\nContent-Length: " + std::to_string(body.size()) +
         "\r\nConnection: close\r\n\r\n" + body;
}

std::string get_with_host(const std::string& host) {
  return "GET /v1/collections HTTP/1.1\r\nHost: " + host + "\r\nConnection: close\r\n\r\n";
}

TEST(CrossSite, Item6KeylessDaemonRefusesForeignOriginsAndRebindHosts) {
  TempDir dir;
  Daemon daemon({"--db", dir.file("index.db"), "--listen", "127.0.0.1:0"}, dir.file("log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  const std::string port = std::to_string(daemon.port());
  const std::string local = "127.0.0.1:" + port;

  // A foreign page's write: refused, nothing created.
  for (const std::string origin : {"https://evil.example", "null", "http://127.0.0.1:1"}) {
    SCOPED_TRACE(origin);
    const RawResponse r = raw_exchange(daemon.port(), cross_site_post(local, origin));
    EXPECT_EQ(r.status, 403) << r.head;
    EXPECT_EQ(code_of(r), "origin_not_allowed");
  }
  // DNS rebinding: the page's own origin, but a Host that names no loopback address.
  for (const std::string& host : std::vector<std::string>{"evil.example:" + port,
                                                          "127.0.0.1.evil.example",
                                                          "localhost.evil.example:" + port, ""}) {
    SCOPED_TRACE(host);
    const RawResponse write =
        raw_exchange(daemon.port(), cross_site_post(host, "http://" + host));
    EXPECT_EQ(write.status, 403) << write.head;
    const RawResponse read = raw_exchange(daemon.port(), get_with_host(host));
    EXPECT_EQ(read.status, 403) << read.head;
    EXPECT_EQ(code_of(read), "host_not_allowed");
  }
  httplib::Client client("127.0.0.1", daemon.port());
  auto list = client.Get("/v1/collections");
  ASSERT_TRUE(list);
  EXPECT_EQ(list->body, R"({"collections":[]})");

  // What stays allowed: the daemon's own page (same origin), tools that send no Origin, and
  // every loopback spelling of the host.
  for (const std::string& host :
       std::vector<std::string>{local, "localhost:" + port, "[::1]:" + port, "127.0.0.2"}) {
    SCOPED_TRACE(host);
    EXPECT_EQ(raw_exchange(daemon.port(), get_with_host(host)).status, 200);
  }
  const RawResponse own = raw_exchange(daemon.port(), cross_site_post(local, "http://" + local));
  EXPECT_EQ(own.status, 201) << own.body;
  auto created = client.Post("/v1/collections", R"({"name":"by-curl"})", "application/json");
  EXPECT_EQ(created->status, 201);
}

TEST(CrossSite, Item6KeyedDaemonServesAnyHostButStillRefusesForeignWrites) {
  TempDir dir;
  Daemon daemon({"--db", dir.file("index.db"), "--listen", "127.0.0.1:0"}, dir.file("log"),
                {"REEBDEX_ADMIN_KEY=cross-site-admin-key"});
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  // Behind a proxy the Host is the public name; keys protect the API there.
  EXPECT_EQ(raw_exchange(daemon.port(), get_with_host("search.example.org")).status, 200);
  const std::string post = cross_site_post("search.example.org", "https://evil.example");
  const std::string with_key = post.substr(0, post.find("\r\n") + 2) +
                               "Authorization: Bearer cross-site-admin-key\r\n" +
                               post.substr(post.find("\r\n") + 2);
  const RawResponse r = raw_exchange(daemon.port(), with_key);
  EXPECT_EQ(r.status, 403);
  EXPECT_EQ(code_of(r), "origin_not_allowed");
}

TEST(CrossSite, Item6CorsOriginIsAllowedWithItsPreflight) {
  TempDir dir;
  const std::string app = "https://app.example.org:8443";
  Daemon daemon({"--db", dir.file("index.db"), "--listen", "127.0.0.1:0", "--cors-origin",
                 app + ",http://other.example"},
                dir.file("log"));
  ASSERT_GT(daemon.port(), 0) << daemon.log();
  const std::string local = "127.0.0.1:" + std::to_string(daemon.port());
  const std::string preflight =
      "OPTIONS /v1/collections HTTP/1.1\r\nHost: " + local + "\r\nOrigin: " + app +
      "\r\nAccess-Control-Request-Method: POST\r\nAccess-Control-Request-Headers: "
      "content-type\r\nConnection: close\r\n\r\n";
  const RawResponse allowed = raw_exchange(daemon.port(), preflight);
  EXPECT_EQ(allowed.status, 204) << allowed.head;
  EXPECT_NE(allowed.head.find("Access-Control-Allow-Origin: " + app), std::string::npos);
  EXPECT_NE(allowed.head.find("Access-Control-Allow-Methods: GET, POST"), std::string::npos)
      << allowed.head;
  const RawResponse post = raw_exchange(daemon.port(), cross_site_post(local, app));
  EXPECT_EQ(post.status, 201) << post.body;
  EXPECT_NE(post.head.find("Access-Control-Allow-Origin: " + app), std::string::npos);

  // Another origin's preflight gets no CORS grant, and its write is refused.
  std::string foreign = preflight;
  foreign.replace(foreign.find(app), app.size(), "https://evil.example");
  const RawResponse refused = raw_exchange(daemon.port(), foreign);
  EXPECT_EQ(refused.head.find("Access-Control-Allow-Origin"), std::string::npos);
  EXPECT_EQ(raw_exchange(daemon.port(), cross_site_post(local, "https://evil.example")).status,
            403);

  // A malformed --cors-origin is a usage error.
  Daemon bad({"--db", dir.file("other.db"), "--listen", "127.0.0.1:0", "--cors-origin",
              "https://app.example.org/"},
             dir.file("bad.log"));
  EXPECT_EQ(bad.wait_exit(std::chrono::seconds(10)), 2);
  EXPECT_NE(bad.log().find("--cors-origin"), std::string::npos) << bad.log();
}

}  // namespace
