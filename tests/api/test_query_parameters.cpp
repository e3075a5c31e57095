// Issue 11, items 3 and 4, on the real daemon on a loopback port: every route of the route table
// (iterated, so that a new route cannot escape) refuses a query parameter it does not take with
// 400 invalid_parameter naming it, where a typo such as ?lable= used to be ignored: the request
// is otherwise one the route serves, and the index reads back unchanged. The refusal comes after
// the key (a stranger learns nothing) and before the body (Expect: 100-continue is answered at
// once). The parameters each route does take still work.
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "api/route_table.h"
#include "core/mesh/mesh_writing.h"
#include "support/http_testing.h"
#include "support/index_fingerprint.h"
#include "support/raw_http.h"
#include "support/shapes.h"

namespace {

using nlohmann::json;
using reebdex::RouteSpec;
using reebdex::testing::body_json;
using reebdex::testing::Daemon;
using reebdex::testing::error_code;
using reebdex::testing::TempDir;
using namespace std::chrono_literals;

const std::string kAdmin = "query-admin-key-5d1e7b";
const std::string kSearch = "query-search-key-93a0c4";

std::string message_of(const httplib::Result& r) {
  const json j = body_json(r);
  return j.is_object() && j.contains("error") ? std::string(j["error"]["message"]) : "";
}

// A daemon with both keys, a collection "c" holding the models "m", "n" and "o".
class QueryParameters : public ::testing::Test {
 protected:
  void SetUp() override {
    daemon_ = std::make_unique<Daemon>(
        std::vector<std::string>{"--db", dir_.file("index.db"), "--listen", "127.0.0.1:0"},
        dir_.file("daemon.log"),
        std::vector<std::string>{"REEBDEX_ADMIN_KEY=" + kAdmin, "REEBDEX_SEARCH_KEY=" + kSearch});
    ASSERT_GT(daemon_->port(), 0) << daemon_->log();
    auto c = client();
    ASSERT_EQ(c.Post("/v1/collections", admin(), R"({"name":"c"})", "application/json")->status,
              201);
    mesh_ = reebdex::off_text(reebdex::shapes::limb(0, 16));
    for (const char* id : {"m", "n", "o"}) {
      auto put = c.Put(std::string("/v1/collections/c/models/") + id + "?format=off", admin(),
                       mesh_, "model/off");
      ASSERT_TRUE(put && put->status == 201) << (put ? put->body : "no answer");
    }
  }

  httplib::Client client() const {
    httplib::Client c("127.0.0.1", daemon_->port());
    c.set_read_timeout(60, 0);
    return c;
  }
  static httplib::Headers admin() { return reebdex::testing::bearer(kAdmin); }
  json fingerprint() const {
    auto c = client();
    return reebdex::testing::index_fingerprint(c, admin());
  }

  // The route with `query` (after what the route needs to succeed), sent with `headers`: a
  // request the route would serve but for `query`. Writes go to the collection "c" and the new
  // model "new", so that each one, served, would change the index.
  httplib::Result send(const RouteSpec& route, const std::string& query,
                       const httplib::Headers& headers) const {
    std::string path(route.path);
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"{collection}", "c"},
                                   {"{id}", route.method == "PUT" ? "new" : "m"},
                                   {"{file}", "app.js"},
                                   {"{alias}", "live"},
                                   {"{task}", "import-1"}})
      if (const auto at = path.find(from); at != std::string::npos)
        path.replace(at, from.size(), to);
    auto c = client();
    if (route.method == "GET") return c.Get(path + "?" + query, headers);
    if (route.method == "DELETE") return c.Delete(path + "?" + query, headers);
    std::string body = mesh_, type = "model/off", needed = "format=off&";
    if (route.path == "/v1/collections") {
      body = R"({"name":"made"})";
      type = "application/json";
      needed.clear();
    } else if (route.path == "/v1/collections/{collection}/import") {
      needed.clear();  // multipart, no query: refused for the parameter before the body matters
    } else if (route.path == "/v1/aliases/{alias}") {
      body = R"({"collection":"c"})";
      type = "application/json";
      needed.clear();
    } else if (route.method == "PATCH") {
      body = R"({"settings":{}})";
      type = "application/json";
      needed.clear();
    } else if (route.path == "/v1/collections/{collection}/models") {
      needed += "id=new&";
    } else if (!route.body) {
      body.clear();
      needed.clear();
    }
    const std::string target = path + "?" + needed + query;
    if (route.method == "PUT") return c.Put(target, headers, body, type);
    if (route.method == "PATCH") return c.Patch(target, headers, body, type);
    return c.Post(target, headers, body, type);
  }

  TempDir dir_{"reebdex-query"};
  std::unique_ptr<Daemon> daemon_;
  std::string mesh_;
};

TEST_F(QueryParameters, EveryRouteRefusesAParameterItDoesNotTake) {
  std::set<std::string_view> every_parameter;
  for (const RouteSpec& route : reebdex::route_table())
    every_parameter.insert(route.query.begin(), route.query.end());
  const json before = fingerprint();
  ASSERT_TRUE(before.is_object()) << before;
  for (const RouteSpec& route : reebdex::route_table()) {
    // A typo, and a parameter some other route takes (?k= on the model list, ?offset= on search).
    std::vector<std::string> foreign = {"lable"};
    for (const std::string_view name : every_parameter)
      if (std::find(route.query.begin(), route.query.end(), name) == route.query.end()) {
        foreign.emplace_back(name);
        break;
      }
    for (const std::string& name : foreign) {
      SCOPED_TRACE(std::string(route.method) + " " + std::string(route.path) + " ?" + name);
      auto r = send(route, name + "=x", admin());
      ASSERT_TRUE(r);
      EXPECT_EQ(r->status, 400) << r->body;
      EXPECT_EQ(error_code(r), "invalid_parameter");
      const std::string message = message_of(r);
      EXPECT_NE(message.find("unknown query parameter '" + name + "' for " +
                             std::string(route.method) + " " + std::string(route.path)),
                std::string::npos)
          << message;
      for (const std::string_view taken : route.query)
        EXPECT_NE(message.find(taken), std::string::npos) << message;
      if (route.query.empty()) {
        EXPECT_NE(message.find("(it takes none)"), std::string::npos) << message;
      }
    }
  }
  EXPECT_EQ(fingerprint(), before);
  // Each of those requests is served without its stray parameter: the refusal was its only
  // cause (here with a model and a collection that change the index).
  auto c = client();
  auto r = c.Post("/v1/collections/c/models?id=new&format=off", admin(), mesh_, "model/off");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 201) << r->body;
  r = c.Post("/v1/collections", admin(), R"({"name":"made"})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 201) << r->body;
  EXPECT_NE(fingerprint(), before);
}

TEST_F(QueryParameters, TheMessageListsWhatTheRouteTakes) {
  auto c = client();
  auto r = c.Post("/v1/collections/c/search?limit=5&format=off", admin(), mesh_, "model/off");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(message_of(r),
            "unknown query parameter 'limit' for POST /v1/collections/{collection}/search "
            "(accepted: k, offset, label, filter, mode, format, filename, geometry)");
  r = c.Get("/v1/collections?limit=5", admin());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(message_of(r),
            "unknown query parameter 'limit' for GET /v1/collections (it takes none)");
  // A name without a value, and a long name, shown cut short and printable.
  r = c.Get("/v1/collections/c/models?offset=1&verbose", admin());
  EXPECT_EQ(message_of(r),
            "unknown query parameter 'verbose' for GET /v1/collections/{collection}/models "
            "(accepted: offset, limit)");
  r = c.Get("/health?" + std::string(5000, 'x') + "%0A=1");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(message_of(r).find("unknown query parameter '" + std::string(64, 'x') + "...'"), 0u)
      << message_of(r);
  // A repeated parameter the route does take is still refused as such.
  r = c.Post("/v1/collections/c/search?k=1&k=2&format=off", admin(), mesh_, "model/off");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(error_code(r), "invalid_parameter");
  EXPECT_NE(message_of(r).find("more than once"), std::string::npos) << message_of(r);
}

TEST_F(QueryParameters, RefusedAfterTheKeyAndBeforeTheBody) {
  const json before = fingerprint();
  auto c = client();
  // Without a key, or with one that is not good enough, the key's answer comes first.
  auto r = c.Post("/v1/collections/c/models?id=new&format=off&lable=x", mesh_, "model/off");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  EXPECT_EQ(message_of(r).find("lable"), std::string::npos);
  r = c.Post("/v1/collections/c/models?id=new&format=off&lable=x",
             reebdex::testing::bearer(kSearch), mesh_, "model/off");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  r = c.Get("/v1/collections/c/models?lable=x");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 401);
  // Expect: 100-continue: refused on the head alone, the megabyte never sent.
  const auto start = std::chrono::steady_clock::now();
  const int fd = reebdex::testing::connect_to(daemon_->port());
  const std::string head =
      "POST /v1/collections/c/search?lable=x HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: "
      "Bearer " +
      kSearch +
      "\r\nContent-Type: model/off\r\nContent-Length: 1000000\r\nExpect: 100-continue\r\n\r\n";
  ::send(fd, head.data(), head.size(), MSG_NOSIGNAL);
  const reebdex::testing::RawResponse refused = reebdex::testing::read_response(fd, 5s);
  ::close(fd);
  EXPECT_EQ(refused.status, 400) << refused.head;
  EXPECT_NE(refused.body.find("'lable'"), std::string::npos) << refused.body;
  EXPECT_LT(std::chrono::steady_clock::now() - start, 3s);
  EXPECT_EQ(fingerprint(), before);
}

TEST_F(QueryParameters, TheParametersEachRouteTakesStillWork) {
  auto c = client();
  auto r = c.Get("/v1/collections/c/models?offset=1&limit=2", admin());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  json j = json::parse(r->body);
  EXPECT_EQ(j["offset"], 1);
  EXPECT_EQ(j["limit"], 2);
  EXPECT_EQ(j["results"].size(), 2u);
  EXPECT_EQ(j["total"], 3);

  r = c.Post("/v1/collections/c/search?k=3&format=off&geometry=1", admin(), mesh_, "model/off");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  j = json::parse(r->body);
  EXPECT_EQ(j["results"].size(), 3u);
  EXPECT_TRUE(j["query"].contains("geometry"));
  // The format from ?filename=, a value-less ?geometry (not "1": no geometry).
  r = c.Post("/v1/collections/c/search?k=1&filename=query.off&geometry", admin(), mesh_,
             "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  j = json::parse(r->body);
  EXPECT_EQ(j["results"].size(), 1u);
  EXPECT_EQ(j["query"]["format"], "off");
  EXPECT_FALSE(j["query"].contains("geometry"));

  r = c.Get("/v1/collections/c/models/m/similar?k=1", admin());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(json::parse(r->body)["results"].size(), 1u);

  r = c.Post("/v1/signatures?geometry=true&filename=mesh.off", admin(), mesh_,
             "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_TRUE(json::parse(r->body).contains("geometry"));

  r = c.Post("/v1/collections/c/models?id=added&label=capsule&format=off", admin(), mesh_,
             "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(json::parse(r->body)["label"], "capsule");
  // Other bytes (the same ones, without an id, would answer with the model that has them).
  r = c.Post("/v1/collections/c/models?filename=named.off", admin(), mesh_ + "\n# named\n",
             "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(json::parse(r->body)["id"], "named");
  r = c.Put("/v1/collections/c/models/m?label=relabelled&filename=m.off", admin(), mesh_,
            "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(json::parse(r->body)["label"], "relabelled");
  r = c.Get("/v1/collections/c/models?limit=10", admin());
  ASSERT_TRUE(r);
  EXPECT_EQ(json::parse(r->body)["total"], 5);
}

}  // namespace
