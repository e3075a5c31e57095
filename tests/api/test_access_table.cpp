// Who may call what, on the real daemon: every route of api/route_table (iterated, so that a new
// route cannot escape) x {admin key, search key, no key, wrong key}, under each key
// configuration of README (both keys, only the admin key: reads open, only the search key: a
// read-only daemon, no keys: open on loopback). A refused request gets 401 "unauthorized" or
// 403 "forbidden" and changes nothing; an allowed one never does. Afterwards no key byte is in
// the daemon's log, its stdout or /metrics, wherever the keys were sent. Also: the daemon
// listens on 127.0.0.1 without --listen, and refuses a non-loopback address without keys.
#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "api/route_table.h"
#include "core/mesh/mesh_writing.h"
#include "support/daemon_process.h"
#include "support/index_fingerprint.h"
#include "support/raw_http.h"
#include "support/shapes.h"

namespace {

using nlohmann::json;
using reebdex::Access;
using reebdex::RouteSpec;
using reebdex::testing::Daemon;
namespace fs = std::filesystem;

// Random-looking, so that no 8-byte piece of them turns up in a log by chance.
const std::string kAdminKey = "Qm7xVt2LpR9wZk4sNc8Hd3Jf";
const std::string kSearchKey = "Yb5nGe1TqW6uXa0Mr7Ko2Pz";
const std::string kWrongKey = "Fh4jDs9Lc2Vn8Bx6Zq3Wt1Ry";

enum class Key { admin, search, none, wrong };
constexpr Key kKeys[] = {Key::admin, Key::search, Key::none, Key::wrong};

const char* key_name(Key key) {
  switch (key) {
    case Key::admin:
      return "admin key";
    case Key::search:
      return "search key";
    case Key::none:
      return "no key";
    case Key::wrong:
      return "wrong key";
  }
  return "?";
}

// What a request gets past the keys: allowed, or refused with 401 or 403.
enum class Outcome { allowed, unauthorized, forbidden };
constexpr Outcome A = Outcome::allowed, U = Outcome::unauthorized, F = Outcome::forbidden;

// One row of README's access table: per access level, the outcome for the admin key, the search
// key, no key and a wrong key.
struct AccessRow {
  Outcome open[4], read[4], write[4];
  const Outcome* row(Access access) const {
    return access == Access::open ? open : access == Access::read ? read : write;
  }
};

struct Configuration {
  const char* name;
  bool admin, search;  // which keys the daemon has
  AccessRow expected;
};

// README, "Access". A key the daemon does not have is just a wrong key to it.
const Configuration kConfigurations[] = {
    {"both keys", true, true, {{A, A, A, A}, {A, A, U, F}, {A, F, U, F}}},
    {"only the admin key", true, false, {{A, A, A, A}, {A, A, A, A}, {A, F, U, F}}},
    {"only the search key", false, true, {{A, A, A, A}, {F, A, U, F}, {F, F, F, F}}},
    {"no keys", false, false, {{A, A, A, A}, {A, A, A, A}, {A, A, A, A}}},
};

httplib::Headers authorization(Key key) {
  switch (key) {
    case Key::admin:
      return {{"Authorization", "Bearer " + kAdminKey}};
    case Key::search:
      return {{"Authorization", "Bearer " + kSearchKey}};
    case Key::wrong:
      return {{"Authorization", "Bearer " + kWrongKey}};
    case Key::none:
      break;
  }
  return {};
}

std::string small_mesh() {
  return reebdex::off_text(reebdex::shapes::limb(0, 16));
}

// The route's template with its parameters filled in: reads address the model "m" in "zoo";
// writes address "scratch" and "victim", so that an allowed write leaves the reads' targets be.
std::string concrete_path(const RouteSpec& route) {
  const bool write = route.access == Access::write;
  std::string path(route.path);
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"{collection}", write ? "scratch" : "zoo"},
        {"{id}", write ? "victim" : "m"}})
    if (const auto at = path.find(from); at != std::string::npos) path.replace(at, from.size(), to);
  return path;
}

httplib::Result send(httplib::Client& c, const RouteSpec& route, const httplib::Headers& headers,
                     int serial) {
  const std::string path = concrete_path(route);
  if (route.method == "GET") return c.Get(path, headers);
  if (route.method == "DELETE") return c.Delete(path, headers);
  std::string body = small_mesh(), type = "application/octet-stream", query = "?format=off";
  if (route.method == "POST" && route.path == "/v1/collections") {
    body = json{{"name", "made-" + std::to_string(serial)}}.dump();
    type = "application/json";
    query.clear();
  } else if (route.method == "POST" && route.path == "/v1/collections/{collection}/models") {
    query += "&id=added-" + std::to_string(serial);
  } else if (route.method == "PATCH") {
    body = R"({"settings": {}})";  // a reindex with the same settings
    type = "application/json";
    query.clear();
  } else if (!route.body) {
    body.clear();
    query.clear();
  }
  if (route.method == "PUT") return c.Put(path + query, headers, body, type);
  if (route.method == "PATCH") return c.Patch(path + query, headers, body, type);
  return c.Post(path + query, headers, body, type);
}

std::string error_code(const httplib::Result& r) {
  const json j = json::parse(r->body, nullptr, false);
  if (!j.is_object() || !j.contains("error")) return "";
  return j["error"]["code"];
}

class AccessTable : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("reebdex-access-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(file("admin.key")) << kAdminKey << "\n";
    std::ofstream(file("search.key")) << kSearchKey << "\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  // A daemon with the configuration's keys, on a fresh index.
  std::unique_ptr<Daemon> start(const Configuration& config, const std::string& db) {
    std::vector<std::string> args = {"--db", file(db), "--listen", "127.0.0.1:0"};
    if (config.admin) args.insert(args.end(), {"--admin-key-file", file("admin.key")});
    if (config.search) args.insert(args.end(), {"--search-key-file", file("search.key")});
    auto daemon = std::make_unique<Daemon>(args, file(db + ".log"));
    EXPECT_GT(daemon->port(), 0) << daemon->log();
    return daemon;
  }

  // "zoo" with the model "m" and "scratch" with "victim", written with a key that may (or, on a
  // read-only daemon, by a daemon that has the admin key first, on the same file).
  void fill(const std::string& db) {
    const Configuration writer{"writer", true, false, {}};
    auto daemon = start(writer, db);
    httplib::Client c("127.0.0.1", daemon->port());
    const auto admin = authorization(Key::admin);
    for (const char* name : {"zoo", "scratch"})
      ASSERT_EQ(
          c.Post("/v1/collections", admin, json{{"name", name}}.dump(), "application/json")->status,
          201);
    for (const char* path :
         {"/v1/collections/zoo/models/m", "/v1/collections/scratch/models/victim"})
      ASSERT_EQ(
          c.Put(std::string(path) + "?format=off", admin, small_mesh(), "application/octet-stream")
              ->status,
          201);
    EXPECT_EQ(daemon->stop(), 0);
  }

  fs::path dir_;
};

// The key that can read everything under a configuration (for the fingerprint).
Key reader(const Configuration& config) {
  return config.search ? Key::search : Key::admin;
}

TEST_F(AccessTable, EveryRouteAndKeyUnderEveryConfiguration) {
  int serial = 0;
  for (const Configuration& config : kConfigurations) {
    SCOPED_TRACE(config.name);
    const std::string db = std::string("index-") + std::to_string(&config - kConfigurations);
    fill(db);
    auto daemon = start(config, db);
    httplib::Client c("127.0.0.1", daemon->port());
    c.set_read_timeout(60, 0);
    for (const RouteSpec& route : reebdex::route_table()) {
      for (const Key key : kKeys) {
        SCOPED_TRACE(std::string(route.method) + " " + std::string(route.path) + " with the " +
                     key_name(key));
        const Outcome expected = config.expected.row(route.access)[int(key)];
        if (expected == Outcome::allowed) {
          auto r = send(c, route, authorization(key), ++serial);
          ASSERT_TRUE(r);
          EXPECT_NE(r->status, 401) << r->body;
          EXPECT_NE(r->status, 403) << r->body;
          EXPECT_LT(r->status, 500) << r->body;
          continue;
        }
        const json before = reebdex::testing::index_fingerprint(c, authorization(reader(config)));
        ASSERT_TRUE(before.is_object()) << before;
        auto r = send(c, route, authorization(key), ++serial);
        ASSERT_TRUE(r);
        const bool unauthorized = expected == Outcome::unauthorized;
        EXPECT_EQ(r->status, unauthorized ? 401 : 403) << r->body;
        EXPECT_EQ(error_code(r), unauthorized ? "unauthorized" : "forbidden") << r->body;
        if (unauthorized) {
          EXPECT_EQ(r->get_header_value("WWW-Authenticate"), "Bearer");
        }
        EXPECT_EQ(reebdex::testing::index_fingerprint(c, authorization(reader(config))), before);
      }
    }
    EXPECT_EQ(daemon->stop(), 0) << daemon->log();
  }
}

// Every window of 8 bytes of `key` that occurs in `text`, or "".
std::string key_piece_in(const std::string& text, const std::string& key) {
  for (std::size_t i = 0; i + 8 <= key.size(); ++i)
    if (text.find(key.substr(i, 8)) != std::string::npos) return key.substr(i, 8);
  return "";
}

TEST_F(AccessTable, KeysAreNeverLoggedWhereverTheyAreSent) {
  const Configuration both = kConfigurations[0];
  fill("index");
  auto daemon = start(both, "index");
  httplib::Client c("127.0.0.1", daemon->port());
  for (const RouteSpec& route : reebdex::route_table())
    for (const Key key : kKeys) ASSERT_TRUE(send(c, route, authorization(key), 0));
  // Keys where they do not belong: the query string, other headers, another scheme, the body.
  for (const std::string& key : {kAdminKey, kSearchKey, kWrongKey}) {
    for (const std::string& query :
         {"?key=" + key, "?access_token=" + key, "?" + key, "?k=3&api_key=" + key + "&x"})
      EXPECT_TRUE(c.Get("/v1/collections" + query));
    EXPECT_TRUE(c.Get("/v1/collections", {{"X-Api-Key", key}, {"Cookie", "key=" + key}}));
    EXPECT_TRUE(c.Get("/v1/collections", {{"Authorization", "Basic " + key}}));
    EXPECT_TRUE(c.Get("/v1/collections", {{"Authorization", key}}));
    EXPECT_TRUE(c.Post("/v1/collections", json{{"name", key}}.dump(), "application/json"));
    EXPECT_TRUE(c.Get("/v1/nothing?key=" + key, authorization(Key::wrong)));
    const auto raw = reebdex::testing::raw_exchange(
        daemon->port(), "GET /v1/collections?key=" + key + " HTTP/1.1\r\nAuthorization: Bearer " +
                            key + "\r\n\r\n");
    EXPECT_GT(raw.status, 0);
  }
  auto metrics = c.Get("/metrics", authorization(Key::admin));
  ASSERT_TRUE(metrics);
  ASSERT_EQ(metrics->status, 200);
  EXPECT_EQ(daemon->stop(), 0);
  const std::string log = daemon->log();
  EXPECT_NE(log.find("GET /v1/collections?"), std::string::npos) << log;
  for (const std::string& key : {kAdminKey, kSearchKey, kWrongKey}) {
    EXPECT_EQ(key_piece_in(log, key), "") << log;
    EXPECT_EQ(key_piece_in(daemon->stdout_text(), key), "") << daemon->stdout_text();
    EXPECT_EQ(key_piece_in(metrics->body, key), "") << metrics->body;
  }
}

TEST_F(AccessTable, ListensOnLoopbackByDefault) {
  // Without --listen: 127.0.0.1:8080. Port 8080 may be taken on this machine, so either outcome
  // names the host: "listening on 127.0.0.1:8080" or "cannot listen on 127.0.0.1:8080".
  Daemon daemon({"--db", file("index")}, file("daemon.log"));
  if (daemon.port() > 0) {
    EXPECT_EQ(daemon.stdout_text(), "listening on 127.0.0.1:8080\n");
    EXPECT_EQ(daemon.stop(), 0);
  } else {
    EXPECT_EQ(daemon.wait_exit(std::chrono::seconds(30)), 1);
    EXPECT_NE(daemon.log().find("cannot listen on 127.0.0.1:8080"), std::string::npos)
        << daemon.log();
  }
}

TEST_F(AccessTable, WithoutKeysOnlyLoopbackAddresses) {
  // Not loopback, or not an address at all (a name that merely starts like one).
  for (const std::string host : {"0.0.0.0", "[::]", "192.0.2.1", "127.example.com",
                                 "localhost.example.com", "::ffff:0.0.0.0"}) {
    SCOPED_TRACE(host);
    Daemon refused({"--db", file("index"), "--listen", host + ":0"}, file("refused.log"));
    EXPECT_EQ(refused.port(), 0);
    EXPECT_EQ(refused.wait_exit(std::chrono::seconds(30)), 2);
    EXPECT_NE(refused.log().find("refusing to listen on"), std::string::npos) << refused.log();
  }
  for (const std::string host : {"127.0.0.1", "127.0.0.2", "localhost"}) {
    SCOPED_TRACE(host);
    Daemon open({"--db", file("index"), "--listen", host + ":0"}, file("open.log"));
    EXPECT_GT(open.port(), 0) << open.log();
    EXPECT_EQ(open.stop(), 0);
  }
}

}  // namespace
