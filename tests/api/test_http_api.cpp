// The daemon as its users meet it: the real `reebdex serve` started as a child process on a free
// port, driven over HTTP with cpp-httplib's client. TOSCA meshes are indexed and searched with
// poses held back; errors, body limits, keys, restarts, snapshots and SIGTERM are checked.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/daemon_process.h"
#include "support/raw_http.h"

namespace {

using nlohmann::json;
using reebdex::testing::Daemon;
namespace fs = std::filesystem;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";
const std::string kAdminKey = "admin-key-for-tests-0123456789";
const std::string kSearchKey = "search-key-for-tests-9876543210";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string mesh(const std::string& name) {
  const std::string bytes = read_file(kMeshes + name + ".off");
  EXPECT_FALSE(bytes.empty()) << "missing " << kMeshes << name << ".off";
  return bytes;
}

// A fresh folder per test, removed at the end.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::path(::testing::TempDir()) /
            ("reebdex-http-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

httplib::Headers bearer(const std::string& key) {
  return {{"Authorization", "Bearer " + key}};
}

json body_json(const httplib::Result& r) {
  if (!r) return json();
  return json::parse(r->body, nullptr, false);
}

std::string error_code(const httplib::Result& r) {
  const json j = body_json(r);
  if (!j.is_object() || !j.contains("error")) return "(no JSON error: " + (r ? r->body : "") + ")";
  EXPECT_TRUE(j["error"].contains("message"));
  return j["error"]["code"];
}

class HttpApi : public ::testing::Test {
 protected:
  // Starts the daemon on dir's database with both keys (by file) and `extra` arguments.
  std::unique_ptr<Daemon> start(std::vector<std::string> extra = {}, bool keys = true) {
    std::vector<std::string> args = {"--db", db(), "--listen", "127.0.0.1:0", "--threads", "4"};
    if (keys) {
      std::ofstream(dir.file("admin.key")) << kAdminKey << "\n";
      std::ofstream(dir.file("search.key")) << kSearchKey << "\n";
      args.insert(args.end(), {"--admin-key-file", dir.file("admin.key"), "--search-key-file",
                               dir.file("search.key")});
    }
    args.insert(args.end(), extra.begin(), extra.end());
    auto daemon = std::make_unique<Daemon>(args, dir.file("daemon.log"));
    EXPECT_GT(daemon->port(), 0) << daemon->log();
    return daemon;
  }

  std::unique_ptr<httplib::Client> client(const Daemon& d) {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", d.port());
    c->set_read_timeout(120, 0);
    c->set_write_timeout(120, 0);
    return c;
  }

  std::string db() const { return dir.file("index.sqlite3"); }

  void create_collection(httplib::Client& c, const std::string& name) {
    auto r = c.Post("/v1/collections", bearer(kAdminKey), json{{"name", name}}.dump(),
                    "application/json");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 201) << r->body;
  }

  void add(httplib::Client& c, const std::string& collection, const std::string& name,
           const std::string& label) {
    auto r = c.Post(
        "/v1/collections/" + collection + "/models?format=off&id=" + name + "&label=" + label,
        bearer(kAdminKey), mesh(name), "application/octet-stream");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 201) << r->body;
  }

  // Two or three poses of four animals; the held-back poses are the queries.
  void index_animals(httplib::Client& c) {
    create_collection(c, "tosca");
    for (const auto& [name, label] :
         std::vector<std::pair<std::string, std::string>>{{"cat0", "cat"},
                                                          {"cat1", "cat"},
                                                          {"cat4", "cat"},
                                                          {"horse0", "horse"},
                                                          {"horse5", "horse"},
                                                          {"horse7", "horse"},
                                                          {"centaur0", "centaur"},
                                                          {"centaur1", "centaur"},
                                                          {"dog0", "dog"},
                                                          {"dog1", "dog"},
                                                          {"david0", "david"},
                                                          {"david1", "david"}})
      add(c, "tosca", name, label);
  }

  TempDir dir;
};

TEST_F(HttpApi, HealthReadyAndJsonErrorsForUnknownRoutes) {
  auto daemon = start();
  auto c = client(*daemon);
  auto health = c->Get("/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(body_json(health)["status"], "ok");
  auto ready = c->Get("/ready");
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->status, 200);
  EXPECT_EQ(body_json(ready)["status"], "ready");

  auto unknown = c->Get("/v2/nothing/here", bearer(kSearchKey));
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_EQ(unknown->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(error_code(unknown), "not_found");

  auto wrong_method = c->Delete("/v1/snapshot", bearer(kAdminKey));
  ASSERT_TRUE(wrong_method);
  EXPECT_EQ(wrong_method->status, 405);
  EXPECT_EQ(error_code(wrong_method), "method_not_allowed");
  EXPECT_EQ(wrong_method->get_header_value("Allow"), "POST");

  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

TEST_F(HttpApi, IndexSearchSimilarListAndDelete) {
  auto daemon = start();
  auto c = client(*daemon);
  index_animals(*c);

  // A pose that was held back finds its own class first.
  for (const auto& [query, label] : std::vector<std::pair<std::string, std::string>>{
           {"cat2", "cat"}, {"horse6", "horse"}, {"centaur2", "centaur"}, {"dog2", "dog"}}) {
    auto r = c->Post("/v1/collections/tosca/search?k=5&format=off", bearer(kSearchKey), mesh(query),
                     "application/octet-stream");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    const json j = body_json(r);
    ASSERT_EQ(j["results"].size(), 5u);
    EXPECT_EQ(j["results"][0]["label"], label) << query << ": " << j["results"].dump();
    double previous = -1;
    for (const auto& result : j["results"]) {
      for (const char* key : {"id", "label", "distance", "matches"})
        EXPECT_TRUE(result.contains(key)) << key;
      EXPECT_GE(result["distance"].get<double>(), previous);
      previous = result["distance"];
      ASSERT_FALSE(result["matches"].empty());
      for (const char* key : {"query_chart", "model_chart", "distance"})
        EXPECT_TRUE(result["matches"][0].contains(key)) << key;
    }
    EXPECT_GT(j["query"]["vertices"].get<int>(), 4900);  // after cleaning
    EXPECT_GT(j["query"]["charts"].get<int>(), 0);
    for (const char* key : {"analysis", "ranking", "total"})
      EXPECT_GE(j["timings_ms"][key].get<double>(), 0) << key;
  }

  // Multipart upload of a query, the format from the part's file name.
  {
    httplib::MultipartFormDataItems items = {{"mesh", mesh("cat3"), "cat3.off", ""}};
    auto r = c->Post("/v1/collections/tosca/search?k=1", bearer(kSearchKey), items);
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    EXPECT_EQ(body_json(r)["results"][0]["label"], "cat");
  }

  // Similar to a stored model: itself left out, its class first.
  auto similar = c->Get("/v1/collections/tosca/models/horse0/similar?k=3", bearer(kSearchKey));
  ASSERT_TRUE(similar);
  ASSERT_EQ(similar->status, 200) << similar->body;
  const json s = body_json(similar);
  ASSERT_EQ(s["results"].size(), 3u);
  for (const auto& r : s["results"]) EXPECT_NE(r["id"], "horse0");
  EXPECT_EQ(s["results"][0]["label"], "horse");
  EXPECT_EQ(s["query"]["id"], "horse0");

  // Paging: three pages of 5, 5 and 2 cover the 12 models exactly once.
  std::set<std::string> seen;
  for (int offset = 0; offset < 15; offset += 5) {
    auto page = c->Get("/v1/collections/tosca/models?offset=" + std::to_string(offset) + "&limit=5",
                       bearer(kSearchKey));
    ASSERT_TRUE(page);
    ASSERT_EQ(page->status, 200) << page->body;
    const json p = body_json(page);
    EXPECT_EQ(p["total"], 12);
    EXPECT_EQ(p["offset"], offset);
    EXPECT_EQ(p["limit"], 5);
    EXPECT_EQ(p["results"].size(), offset < 10 ? 5u : 2u);
    for (const auto& m : p["results"]) seen.insert(m["id"].get<std::string>());
  }
  EXPECT_EQ(seen.size(), 12u);

  auto model = c->Get("/v1/collections/tosca/models/dog1", bearer(kSearchKey));
  ASSERT_TRUE(model);
  ASSERT_EQ(model->status, 200) << model->body;
  const json m = body_json(model);
  EXPECT_EQ(m["label"], "dog");
  EXPECT_EQ(m["vertices"], 5000);
  EXPECT_EQ(m["charts"].size(), m["chart_count"].get<std::size_t>());
  EXPECT_EQ(m["charts"][0]["signature"].size(), 64u);

  auto stored = c->Get("/v1/collections/tosca/models/dog1/mesh", bearer(kSearchKey));
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->status, 200);
  EXPECT_EQ(stored->body, mesh("dog1"));

  auto stats = c->Get("/v1/collections/tosca", bearer(kSearchKey));
  ASSERT_TRUE(stats);
  EXPECT_EQ(body_json(stats)["models"], 12);

  // Delete a model: gone from the listing and from searches.
  auto deleted = c->Delete("/v1/collections/tosca/models/cat0", bearer(kAdminKey));
  ASSERT_TRUE(deleted);
  EXPECT_EQ(deleted->status, 204);
  auto gone = c->Get("/v1/collections/tosca/models/cat0", bearer(kSearchKey));
  ASSERT_TRUE(gone);
  EXPECT_EQ(gone->status, 404);
  EXPECT_EQ(error_code(gone), "model_not_found");
  auto search = c->Post("/v1/collections/tosca/search?k=20&format=off", bearer(kSearchKey),
                        mesh("cat2"), "application/octet-stream");
  ASSERT_TRUE(search);
  const json after = body_json(search);
  EXPECT_EQ(after["results"].size(), 11u);
  for (const auto& r : after["results"]) EXPECT_NE(r["id"], "cat0");

  auto drop = c->Delete("/v1/collections/tosca", bearer(kAdminKey));
  ASSERT_TRUE(drop);
  EXPECT_EQ(drop->status, 204);
  auto no_collection = c->Get("/v1/collections/tosca/models", bearer(kSearchKey));
  ASSERT_TRUE(no_collection);
  EXPECT_EQ(no_collection->status, 404);
  EXPECT_EQ(error_code(no_collection), "collection_not_found");
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

TEST_F(HttpApi, PutReplacesAndIdsArePercentDecoded) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "poses");
  // "chat ü/1" cannot be a path segment ('/'), "chat ü" can.
  auto created = c->Put("/v1/collections/poses/models/chat%20%C3%BC?label=cat", bearer(kAdminKey),
                        mesh("cat0"), "model/x-off");
  ASSERT_TRUE(created);
  ASSERT_EQ(created->status, 201) << created->body;
  EXPECT_EQ(body_json(created)["id"], "chat \xC3\xBC");
  auto replaced = c->Put("/v1/collections/poses/models/chat%20%C3%BC?label=cat", bearer(kAdminKey),
                         mesh("cat1"), "model/x-off");
  ASSERT_TRUE(replaced);
  EXPECT_EQ(replaced->status, 200) << replaced->body;
  auto again = c->Post("/v1/collections/poses/models?id=chat%20%C3%BC&format=off",
                       bearer(kAdminKey), mesh("cat1"), "application/octet-stream");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 409);
  EXPECT_EQ(error_code(again), "model_exists");
  auto slash = c->Get("/v1/collections/poses/models/chat%2F1", bearer(kSearchKey));
  ASSERT_TRUE(slash);
  EXPECT_EQ(slash->status, 400);
  EXPECT_EQ(error_code(slash), "invalid_path");
  auto list = c->Get("/v1/collections/poses/models", bearer(kSearchKey));
  ASSERT_TRUE(list);
  const json l = body_json(list);
  ASSERT_EQ(l["total"], 1);
  EXPECT_EQ(l["results"][0]["id"], "chat \xC3\xBC");
  EXPECT_EQ(l["results"][0]["content_hash"].get<std::string>().size(), 64u);
  EXPECT_EQ(daemon->stop(), 0);
}

TEST_F(HttpApi, ErrorsAreJsonWithStableCodes) {
  auto daemon = start({"--max-body", "64k", "--max-vertices", "4000"});
  auto c = client(*daemon);
  create_collection(*c, "tosca");

  auto post = [&](const std::string& path, const std::string& body) {
    return c->Post(path, bearer(kAdminKey), body, "application/octet-stream");
  };
  auto nan = post("/v1/signatures?format=off", "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n");
  ASSERT_TRUE(nan);
  EXPECT_EQ(nan->status, 400);
  EXPECT_EQ(error_code(nan), "mesh_coordinates_not_finite");
  // A single triangle: open, and its hole cannot be capped.
  auto open = post("/v1/collections/tosca/models?id=tri&format=off",
                   "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n");
  ASSERT_TRUE(open);
  EXPECT_EQ(open->status, 422);
  EXPECT_EQ(error_code(open), "mesh_open");
  auto garbage = post("/v1/signatures", std::string(1000, '\x01'));
  ASSERT_TRUE(garbage);
  EXPECT_EQ(garbage->status, 415);
  EXPECT_EQ(error_code(garbage), "mesh_format_unknown");
  auto empty = post("/v1/signatures", "");
  ASSERT_TRUE(empty);
  EXPECT_EQ(empty->status, 400);
  EXPECT_EQ(error_code(empty), "mesh_missing");
  auto bad_k = post("/v1/collections/tosca/search?k=0&format=off", "OFF\n");
  ASSERT_TRUE(bad_k);
  EXPECT_EQ(bad_k->status, 400);
  EXPECT_EQ(error_code(bad_k), "invalid_parameter");
  auto no_collection = post("/v1/collections/nope/search?format=off", "OFF\n");
  ASSERT_TRUE(no_collection);
  EXPECT_EQ(no_collection->status, 404);
  EXPECT_EQ(error_code(no_collection), "collection_not_found");
  auto exists =
      c->Post("/v1/collections", bearer(kAdminKey), R"({"name":"tosca"})", "application/json");
  ASSERT_TRUE(exists);
  EXPECT_EQ(exists->status, 409);
  EXPECT_EQ(error_code(exists), "collection_exists");
  auto bad_json = c->Post("/v1/collections", bearer(kAdminKey), "{", "application/json");
  ASSERT_TRUE(bad_json);
  EXPECT_EQ(bad_json->status, 400);
  EXPECT_EQ(error_code(bad_json), "invalid_json");

  // A vertex count over --max-vertices: refused from the header (a small header, under the
  // body limit).
  auto too_many = post("/v1/signatures?format=off", "OFF\n5000 9996 0\n0 0 0\n");
  ASSERT_TRUE(too_many);
  EXPECT_EQ(too_many->status, 422);
  EXPECT_EQ(error_code(too_many), "mesh_too_many_vertices");

  // Over the 64 KiB limit, however the body is sent: with a Content-Length, chunked, gzip.
  const std::string big = mesh("cat0");  // about 450 KB
  ASSERT_GT(big.size(), 64u << 10);
  auto sized = post("/v1/signatures?format=off", big);
  ASSERT_TRUE(sized);
  EXPECT_EQ(sized->status, 413);
  EXPECT_EQ(error_code(sized), "body_too_large");

  auto chunked = c->Post(
      "/v1/signatures?format=off", bearer(kAdminKey),
      [&](std::size_t offset, httplib::DataSink& sink) {
        if (offset >= big.size()) {
          sink.done();
          return true;
        }
        return sink.write(big.data() + offset, std::min<std::size_t>(16384, big.size() - offset));
      },
      "application/octet-stream");
  ASSERT_TRUE(chunked);
  EXPECT_EQ(chunked->status, 413);
  EXPECT_EQ(error_code(chunked), "body_too_large");

  {
    httplib::Client gz("127.0.0.1", daemon->port());
    gz.set_compress(true);  // Content-Encoding: gzip; the compressed size is under the limit
    auto r =
        gz.Post("/v1/signatures?format=off", bearer(kAdminKey), big, "application/octet-stream");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 413);
    EXPECT_EQ(error_code(r), "body_too_large");
  }
  // The daemon still serves after all that.
  auto health = c->Get("/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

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

TEST_F(HttpApi, RestartFindsTheModelsAgain) {
  json before;
  {
    auto daemon = start();
    auto c = client(*daemon);
    index_animals(*c);
    auto r = c->Post("/v1/collections/tosca/search?k=12&format=off", bearer(kSearchKey),
                     mesh("horse6"), "application/octet-stream");
    ASSERT_TRUE(r);
    before = body_json(r)["results"];
    EXPECT_EQ(daemon->stop(), 0) << daemon->log();
  }
  auto daemon = start();
  auto c = client(*daemon);
  auto list = c->Get("/v1/collections/tosca/models?limit=100", bearer(kSearchKey));
  ASSERT_TRUE(list);
  EXPECT_EQ(body_json(list)["total"], 12);
  auto r = c->Post("/v1/collections/tosca/search?k=12&format=off", bearer(kSearchKey),
                   mesh("horse6"), "application/octet-stream");
  ASSERT_TRUE(r);
  const json after = body_json(r)["results"];
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i) {
    EXPECT_EQ(after[i]["id"], before[i]["id"]);
    EXPECT_NEAR(after[i]["distance"].get<double>(), before[i]["distance"].get<double>(), 1e-6);
  }
  EXPECT_EQ(daemon->stop(), 0);
}

TEST_F(HttpApi, SnapshotIsAnIndexOfItsOwn) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "tosca");
  add(*c, "tosca", "cat0", "cat");
  add(*c, "tosca", "horse0", "horse");
  auto r = c->Post("/v1/snapshot", bearer(kAdminKey), "", "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/vnd.sqlite3");
  ASSERT_GT(r->body.size(), 16u);
  EXPECT_EQ(r->body.substr(0, 16), std::string("SQLite format 3\0", 16));
  EXPECT_EQ(daemon->stop(), 0);
  // Nothing left behind next to the database.
  for (const auto& entry : fs::directory_iterator(dir.path()))
    EXPECT_EQ(entry.path().filename().string().find("snapshot"), std::string::npos) << entry.path();

  // The copy serves on its own, as a read replica would.
  const std::string copy = dir.file("copy.sqlite3");
  std::ofstream(copy, std::ios::binary) << r->body;
  Daemon replica(
      {"--db", copy, "--listen", "127.0.0.1:0", "--search-key-file", dir.file("search.key")},
      dir.file("replica.log"));
  ASSERT_GT(replica.port(), 0) << replica.log();
  auto rc = client(replica);
  auto similar = rc->Get("/v1/collections/tosca/models/cat0/similar?k=1", bearer(kSearchKey));
  ASSERT_TRUE(similar);
  ASSERT_EQ(similar->status, 200) << similar->body;
  EXPECT_EQ(body_json(similar)["results"][0]["id"], "horse0");
  EXPECT_EQ(replica.stop(), 0);
}

TEST_F(HttpApi, MetricsCountRequestsModelsAndSignatures) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "tosca");
  add(*c, "tosca", "cat0", "cat");
  c->Get("/nothing");
  // A request is counted when its log line is written, just after its response: poll.
  std::string m;
  for (int i = 0; i < 100; ++i) {
    auto r = c->Get("/metrics", bearer(kSearchKey));
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200);
    m = r->body;
    if (m.find("status=\"404\"") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_NE(m.find("reebdex_requests_total{route=\"/v1/collections/{collection}/models\","
                   "status=\"201\"} 1"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("reebdex_requests_total{route=\"unmatched\",status=\"404\"} 1"),
            std::string::npos);
  EXPECT_NE(m.find("reebdex_request_duration_seconds_bucket{route=\"/v1/collections\",le="),
            std::string::npos);
  EXPECT_NE(m.find("reebdex_models{collection=\"tosca\"} 1"), std::string::npos);
  EXPECT_NE(m.find("reebdex_signature_seconds_count 1"), std::string::npos);
  EXPECT_NE(m.find("reebdex_errors_total{code=\"not_found\"} 1"), std::string::npos);
  EXPECT_EQ(daemon->stop(), 0);
}

TEST_F(HttpApi, SigtermLetsTheRequestInFlightFinish) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "tosca");
  add(*c, "tosca", "cat0", "cat");
  // A search whose body arrives slowly: SIGTERM comes while it is being received. The request
  // asks for 100 Continue, so the test knows a worker holds it before the signal is sent
  // (a client's first bytes alone may still sit in the accept queue, which stop() drops).
  const std::string query = mesh("cat1");
  const int fd = reebdex::testing::connect_to(daemon->port());
  ASSERT_GE(fd, 0);
  const std::string head =
      "POST /v1/collections/tosca/search?k=1&format=off HTTP/1.1\r\n"
      "Host: x\r\nAuthorization: Bearer " +
      kSearchKey + "\r\nContent-Length: " + std::to_string(query.size()) +
      "\r\nExpect: 100-continue\r\nConnection: close\r\n\r\n";
  ASSERT_EQ(::send(fd, head.data(), head.size(), MSG_NOSIGNAL), ssize_t(head.size()));
  const auto continued = reebdex::testing::read_head(fd, std::chrono::seconds(30));
  ASSERT_EQ(continued.status, 100) << continued.head;
  const auto stopping = std::chrono::steady_clock::now();
  ::kill(daemon->pid(), SIGTERM);
  for (std::size_t offset = 0; offset < query.size(); offset += 64 << 10) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::size_t n = std::min<std::size_t>(64 << 10, query.size() - offset);
    ASSERT_EQ(::send(fd, query.data() + offset, n, MSG_NOSIGNAL), ssize_t(n));
  }
  const auto answer = reebdex::testing::read_response(fd, std::chrono::seconds(60));
  ::close(fd);
  EXPECT_EQ(answer.status, 200) << answer.head;
  EXPECT_EQ(json::parse(answer.body, nullptr, false)["results"][0]["id"], "cat0") << answer.body;
  EXPECT_EQ(daemon->wait_exit(std::chrono::seconds(30)), 0) << daemon->log();
  EXPECT_LT(std::chrono::steady_clock::now() - stopping, std::chrono::seconds(20));
  EXPECT_NE(daemon->log().find("SIGTERM, stopping"), std::string::npos);
}

}  // namespace
