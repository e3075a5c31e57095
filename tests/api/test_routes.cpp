// install_routes() on an in-process cpp-httplib server over a temporary index: the route table
// against api/openapi.yaml, every route registered, and the edges of HTTP that the library leaves
// open (docs/api.md, Bodies): chunked and gzip bodies over the limit, Expect: 100-continue,
// requests without a length, encoded slashes, JSON bodies on every error.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "api/route_table.h"
#include "api/routes.h"
#include "support/raw_http.h"

namespace {

using reebdex::testing::connect_to;
using reebdex::testing::RawResponse;
using reebdex::testing::read_response;

using nlohmann::json;
namespace fs = std::filesystem;
using reebdex::route_table;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t indent_of(const std::string& line) {
  return line.find_first_not_of(' ');
}

// The value of `key: value` in one YAML parameter's text (block or {flow} style), or "".
std::string yaml_field(const std::string& text, const std::string& key) {
  const std::regex pattern("(^|[\\s{,-])" + key + ": *\"?([^,}\"\\s]+)");
  std::smatch m;
  return std::regex_search(text, m, pattern) ? m[2].str() : std::string();
}

// The query parameters of the OpenAPI file's operations, by (method, path): two-space keys under
// `paths:` are paths, four-space get/post/put/patch/delete keys their operations. A
// `parameters:` list, of a path (for all its operations) or of an operation, holds parameters
// written out or $refs to `components: parameters:`; only those `in: query` are kept.
using Operations = std::map<std::pair<std::string, std::string>, std::set<std::string>>;
Operations openapi_operations(const std::string& yaml) {
  std::vector<std::string> lines;
  {
    std::istringstream in(yaml);
    for (std::string line; std::getline(in, line);)
      if (line.find_first_not_of(' ') != std::string::npos) lines.push_back(line);
  }
  // The items of the `parameters:` list at lines[at], each as its text; `at` ends past the list.
  auto list_items = [&](std::size_t& at) {
    const std::size_t list_indent = indent_of(lines[at++]);
    std::vector<std::string> items;
    for (; at < lines.size() && indent_of(lines[at]) > list_indent; ++at) {
      if (lines[at].compare(indent_of(lines[at]), 2, "- ") == 0) items.emplace_back();
      if (!items.empty()) items.back() += lines[at] + "\n";
    }
    return items;
  };
  // components: parameters: NAME: {name, in}
  std::map<std::string, std::pair<std::string, std::string>> components;
  std::string top;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i][0] != ' ') top = lines[i];
    if (top != "components:" || lines[i] != "  parameters:") continue;
    for (++i; i < lines.size() && indent_of(lines[i]) > 2;) {
      const std::string key = lines[i].substr(4, lines[i].size() - 5);
      std::string text;
      for (++i; i < lines.size() && indent_of(lines[i]) > 4; ++i) text += lines[i] + "\n";
      components[key] = {yaml_field(text, "name"), yaml_field(text, "in")};
    }
    break;
  }
  auto query_names = [&](const std::vector<std::string>& items) {
    std::set<std::string> out;
    for (const std::string& item : items) {
      std::string name = yaml_field(item, "name"), in = yaml_field(item, "in");
      const std::string ref = yaml_field(item, "\\$ref");
      if (const auto slash = ref.rfind('/'); !ref.empty()) {
        const auto it = components.find(ref.substr(slash + 1));
        EXPECT_NE(it, components.end()) << ref;
        if (it != components.end()) std::tie(name, in) = it->second;
      }
      if (in == "query") out.insert(name);
    }
    return out;
  };
  Operations out;
  std::string path;
  std::set<std::string> path_query;  // the path's own parameters, for each of its operations
  std::vector<std::pair<std::string, std::string>> path_operations;
  for (std::size_t i = 0; i < lines.size();) {
    const std::string& line = lines[i];
    if (line[0] != ' ') top = line;
    if (top != "paths:" || line[0] != ' ') {
      ++i;
      continue;
    }
    if (indent_of(line) == 2) {
      path = line.substr(2, line.size() - 3);
      path_query.clear();
      path_operations.clear();
    } else if (line == "    parameters:") {
      path_query = query_names(list_items(i));
      for (const auto& op : path_operations) out[op].insert(path_query.begin(), path_query.end());
      continue;
    } else if (std::regex_match(line, std::regex("    (get|post|put|patch|delete):"))) {
      std::string method = line.substr(4, line.size() - 5);
      for (char& c : method) c = char(std::toupper(static_cast<unsigned char>(c)));
      path_operations.emplace_back(method, path);
      out[{method, path}] = path_query;
    } else if (line == "      parameters:" && !path_operations.empty()) {
      const auto names = query_names(list_items(i));
      out[path_operations.back()].insert(names.begin(), names.end());
      continue;
    }
    ++i;
  }
  return out;
}

TEST(OpenApi, DocumentsEveryRouteAndNoOther) {
  const fs::path spec =
      fs::path(__FILE__).parent_path().parent_path().parent_path() / "api" / "openapi.yaml";
  const std::string yaml = read_file(spec.string());
  ASSERT_FALSE(yaml.empty()) << spec;
  const Operations documented = openapi_operations(yaml);
  std::set<std::pair<std::string, std::string>> served;
  for (const auto& r : route_table()) served.emplace(std::string(r.method), std::string(r.path));
  for (const auto& op : served)
    EXPECT_TRUE(documented.count(op)) << op.first << " " << op.second << " is not in openapi.yaml";
  for (const auto& [op, query] : documented)
    EXPECT_TRUE(served.count(op)) << op.first << " " << op.second << " is documented, not served";
  EXPECT_EQ(documented.size(), route_table().size());
}

// The query parameters a route takes (all others are refused) are those its operation lists.
TEST(OpenApi, DocumentsEachRoutesQueryParameters) {
  const fs::path spec =
      fs::path(__FILE__).parent_path().parent_path().parent_path() / "api" / "openapi.yaml";
  const Operations documented = openapi_operations(read_file(spec.string()));
  // The reader itself: a parameter written out, $refs, and a path-level parameter (not query).
  EXPECT_EQ(documented.at({"GET", "/v1/collections/{collection}/models"}),
            (std::set<std::string>{"offset", "limit"}));
  EXPECT_EQ(documented.at({"POST", "/v1/signatures"}),
            (std::set<std::string>{"format", "filename", "geometry"}));
  EXPECT_EQ(documented.at({"GET", "/web/{file}"}), std::set<std::string>{});
  for (const auto& r : route_table()) {
    const auto it = documented.find({std::string(r.method), std::string(r.path)});
    if (it == documented.end()) continue;  // reported by DocumentsEveryRouteAndNoOther
    const std::set<std::string> taken(r.query.begin(), r.query.end());
    EXPECT_EQ(taken.size(), r.query.size()) << r.method << " " << r.path << " lists one twice";
    EXPECT_EQ(taken, it->second) << r.method << " " << r.path
                                 << ": the route table's query parameters, then openapi.yaml's";
  }
}

TEST(RouteTable, RegexesMatchOneSegmentPerParameter) {
  EXPECT_EQ(reebdex::route_regex("/v1/collections/{collection}/models/{id}"),
            "/v1/collections/([^/]+)/models/([^/]+)");
  const auto* similar = reebdex::find_route("GET", "/v1/collections/c/models/m/similar");
  ASSERT_NE(similar, nullptr);
  EXPECT_EQ(similar->path, "/v1/collections/{collection}/models/{id}/similar");
  EXPECT_EQ(reebdex::find_route("GET", "/v1/collections/c/models/m/x"), nullptr);
  EXPECT_EQ(reebdex::find_route("GET", "/v1/collections//models"), nullptr);
  std::string allow;
  EXPECT_TRUE(reebdex::path_has_other_methods("/v1/collections/c/models/m", &allow));
  EXPECT_EQ(allow, "GET, PUT, PATCH, DELETE");
  // Every (method, path) pair once.
  std::set<std::pair<std::string_view, std::string_view>> unique;
  for (const auto& r : route_table()) {
    EXPECT_TRUE(unique.emplace(r.method, r.path).second) << r.path;
    EXPECT_TRUE(r.handler != nullptr) << r.path;
  }
}

std::string code_of(const std::string& body) {
  const json j = json::parse(body, nullptr, false);
  if (!j.is_object() || !j.contains("error")) return "(not a JSON error: " + body + ")";
  return j["error"]["code"];
}

class Routes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("reebdex-routes-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    db_ = (dir_ / "index.sqlite3").string();
    auto opened = reebdex::ModelIndex::open(db_);
    ASSERT_TRUE(opened) << opened.error().message;
    index_ = std::move(*opened);
    context_ = std::make_unique<reebdex::ApiContext>(*index_, db_, 2);
    context_->limits.body.max_bytes = 64 << 10;
    context_->limits.body.drain_bytes = 256 << 10;
  }

  void start() {
    context_->ready = true;
    server_.set_keep_alive_max_count(1);
    reebdex::install_routes(server_, *context_);
    port_ = server_.bind_to_any_port("127.0.0.1");
    ASSERT_GT(port_, 0);
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  void TearDown() override {
    if (thread_.joinable()) {
      server_.stop();
      thread_.join();
    }
    context_.reset();
    index_.reset();
    fs::remove_all(dir_);
  }

  httplib::Client client() {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(60, 0);
    return c;
  }

  RawResponse raw(const std::string& request,
                  std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) {
    const int fd = connect_to(port_);
    EXPECT_GE(fd, 0);
    ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    RawResponse r = read_response(fd, timeout);
    ::close(fd);
    return r;
  }

  void create_collection(const std::string& name) {
    auto c = client();
    auto r = c.Post("/v1/collections", json{{"name", name}}.dump(), "application/json");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 201) << r->body;
  }

  fs::path dir_;
  std::string db_;
  std::unique_ptr<reebdex::ModelIndex> index_;
  std::unique_ptr<reebdex::ApiContext> context_;
  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
};

TEST_F(Routes, EveryTableRouteIsRegistered) {
  start();
  auto c = client();
  for (const auto& route : route_table()) {
    std::string path(route.path);
    for (const auto& [from, to] :
         {std::pair<std::string, std::string>{"{collection}", "c"}, {"{id}", "m"}})
      if (const auto at = path.find(from); at != std::string::npos)
        path.replace(at, from.size(), to);
    httplib::Result r{nullptr, httplib::Error::Unknown};
    if (route.method == "GET")
      r = c.Get(path);
    else if (route.method == "POST")
      r = c.Post(path, "", "application/octet-stream");
    else if (route.method == "PUT")
      r = c.Put(path, "", "application/octet-stream");
    else if (route.method == "PATCH")
      r = c.Patch(path, "", "application/octet-stream");
    else if (route.method == "DELETE")
      r = c.Delete(path);
    ASSERT_TRUE(r) << route.method << " " << path;
    const json body = json::parse(r->body, nullptr, false);
    if (r->status >= 400) {
      const std::string code = code_of(r->body);
      EXPECT_NE(code, "not_found") << route.method << " " << path;
      EXPECT_NE(code, "method_not_allowed") << route.method << " " << path;
    }
  }
}

TEST_F(Routes, UnknownRoutesAndMethodsAnswerJson) {
  start();
  auto c = client();
  auto r = c.Get("/v1/collections/c/models/m/nothing");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  EXPECT_EQ(code_of(r->body), "not_found");
  r = c.Put("/v1/collections", "{}", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 405);
  EXPECT_EQ(r->get_header_value("Allow"), "GET, POST");
  EXPECT_EQ(code_of(r->body), "method_not_allowed");
  // A request line cpp-httplib cannot parse still gets a JSON error.
  const RawResponse garbage = raw("NOT-HTTP\r\n\r\n");
  EXPECT_EQ(garbage.status, 400);
  EXPECT_EQ(code_of(garbage.body), "bad_request");
}

TEST_F(Routes, ReadyOnlyOnceTheContextSaysSo) {
  start();
  auto c = client();
  EXPECT_EQ(c.Get("/ready")->status, 200);
  context_->ready = false;
  auto r = c.Get("/ready");
  EXPECT_EQ(r->status, 503);
  EXPECT_EQ(code_of(r->body), "not_ready");
  EXPECT_EQ(c.Get("/health")->status, 200);
}

TEST_F(Routes, ChunkedBodyOverTheLimitIs413) {
  start();
  std::string request =
      "POST /v1/signatures?format=off HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: chunked\r\n\r\n";
  const std::string chunk(8192, 'x');
  for (int i = 0; i < 16; ++i) request += "2000\r\n" + chunk + "\r\n";  // 128 KiB > 64 KiB
  request += "0\r\n\r\n";
  const RawResponse r = raw(request);
  EXPECT_EQ(r.status, 413) << r.head;
  EXPECT_EQ(code_of(r.body), "body_too_large");
  EXPECT_NE(r.head.find("Connection: close"), std::string::npos) << r.head;
}

TEST_F(Routes, GzipBodyIsLimitedAfterDecompression) {
  start();
  httplib::Client c("127.0.0.1", port_);
  c.set_compress(true);
  // 4 MiB of one byte compresses to a few KiB: under the limit on the wire, far over it inflated.
  auto r =
      c.Post("/v1/signatures?format=off", std::string(4 << 20, ' '), "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_EQ(code_of(r->body), "body_too_large");
  // Under the limit inflated, gzip is read like any body.
  r = c.Post("/v1/signatures?format=off", "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n",
             "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(code_of(r->body), "mesh_coordinates_not_finite");
}

TEST_F(Routes, ContentLengthOverTheLimitIs413) {
  start();
  auto c = client();
  auto r =
      c.Post("/v1/signatures?format=off", std::string(100 << 10, ' '), "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_EQ(code_of(r->body), "body_too_large");
  // Far over: answered from the headers, the body never read.
  const auto start_time = std::chrono::steady_clock::now();
  const RawResponse huge =
      raw("POST /v1/signatures HTTP/1.1\r\nHost: x\r\nContent-Length: 10000000000\r\n\r\n");
  EXPECT_EQ(huge.status, 413);
  EXPECT_EQ(code_of(huge.body), "body_too_large");
  EXPECT_LT(std::chrono::steady_clock::now() - start_time, std::chrono::seconds(2));
}

TEST_F(Routes, ExpectContinueIsRefusedBeforeTheBody) {
  context_->keys = reebdex::ApiKeys("admin", "search");
  start();
  RawResponse r =
      raw("POST /v1/signatures HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer search\r\n"
          "Content-Length: 1000000\r\nExpect: 100-continue\r\n\r\n");
  EXPECT_EQ(r.status, 413);
  EXPECT_EQ(code_of(r.body), "body_too_large");
  r =
      raw("POST /v1/signatures HTTP/1.1\r\nHost: x\r\nContent-Length: 1000\r\n"
          "Expect: 100-continue\r\n\r\n");
  EXPECT_EQ(r.status, 401);
  EXPECT_EQ(code_of(r.body), "unauthorized");
  r =
      raw("POST /v1/collections HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer search\r\n"
          "Content-Length: 10\r\nExpect: 100-continue\r\n\r\n");
  EXPECT_EQ(r.status, 403);
  EXPECT_EQ(code_of(r.body), "forbidden");
}

TEST_F(Routes, RequestsWithoutALengthAreAnsweredAtOnce) {
  start();
  const auto start_time = std::chrono::steady_clock::now();
  // A route that takes a mesh says what is missing (curl -X POST without -d sends no length)...
  RawResponse r = raw("POST /v1/signatures HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(code_of(r.body), "mesh_missing");
  // ...another that needs a body asks for its length.
  r = raw("POST /v1/collections HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(r.status, 411);
  EXPECT_EQ(code_of(r.body), "length_required");
  r = raw("POST /v1/nothing HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(r.status, 404);
  EXPECT_EQ(code_of(r.body), "not_found");
  // A route without a body goes on.
  r = raw("POST /v1/snapshot HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(r.status, 200) << r.head;
  EXPECT_EQ(r.body.substr(0, 15), "SQLite format 3");
  EXPECT_LT(std::chrono::steady_clock::now() - start_time, std::chrono::seconds(3));
}

TEST_F(Routes, EncodedSlashesAndUtf8Segments) {
  start();
  create_collection("caf\xC3\xA9");
  auto c = client();
  auto r = c.Get("/v1/collections/caf%C3%A9");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(json::parse(r->body)["name"], "caf\xC3\xA9");
  // "a%2Fsimilar" must not be read as the model "a" and its /similar route.
  r = c.Get("/v1/collections/caf%C3%A9/models/a%2Fsimilar");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(code_of(r->body), "invalid_path");
  r = c.Post("/v1/collections", R"({"name":"a/b"})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(code_of(r->body), "invalid_name");
}

TEST_F(Routes, MultipartFieldsGiveIdLabelAndFormat) {
  context_->limits.body.max_bytes = 8 << 20;
  start();
  create_collection("tosca");
  auto c = client();
  const std::string mesh = read_file(kMeshes + "wolf0.off");
  ASSERT_FALSE(mesh.empty());
  httplib::MultipartFormDataItems items = {{"mesh", mesh, "upload.bin", ""},
                                           {"id", "wolf zero", "", ""},
                                           {"label", "wolf", "", ""},
                                           {"format", "off", "", ""}};
  auto r = c.Post("/v1/collections/tosca/models", items);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json j = json::parse(r->body);
  EXPECT_EQ(j["id"], "wolf zero");
  EXPECT_EQ(j["label"], "wolf");
  EXPECT_EQ(j["format"], "off");
  EXPECT_EQ(j["charts"].size(), j["chart_count"].get<std::size_t>());
  // Sent percent-encoded (/v1/collections/tosca/models/wolf%20zero); cpp-httplib's client
  // decodes Location headers.
  EXPECT_EQ(r->get_header_value("Location"), "/v1/collections/tosca/models/wolf zero");
  // Without a "mesh" part.
  httplib::MultipartFormDataItems no_mesh = {{"file", mesh, "wolf0.off", ""}};
  r = c.Post("/v1/collections/tosca/models", no_mesh);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(code_of(r->body), "mesh_missing");
  // Without any id: the file name's stem (other bytes: the same ones would answer with the model
  // that has them, "wolf zero").
  httplib::MultipartFormDataItems named = {{"mesh", mesh + "\n# another copy\n", "wolf0.off", ""}};
  r = c.Post("/v1/collections/tosca/models", named);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(json::parse(r->body)["id"], "wolf0");
}

TEST_F(Routes, LogLinesHaveMethodPathStatusAndTime) {
  std::vector<std::string> lines;
  std::mutex mutex;
  context_->log = [&](const std::string& line) {
    std::lock_guard lock(mutex);
    lines.push_back(line);
  };
  context_->keys = reebdex::ApiKeys("secret-admin", "");
  start();
  auto c = client();
  c.Get("/v1/collections", {{"Authorization", "Bearer secret-admin"}});
  c.Get("/missing?key=secret-admin");
  // A line is logged once its response is sent: the two may come in either order.
  for (int i = 0; i < 100 && lines.size() < 2; ++i) {
    mutex.unlock();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    mutex.lock();
  }
  ASSERT_EQ(lines.size(), 2u);
  std::sort(lines.begin(), lines.end(), [](const std::string& a, const std::string& b) {
    return a.find("/missing") > b.find("/missing");
  });
  EXPECT_NE(lines[0].find(" 127.0.0.1 GET /v1/collections 200 "), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("ms"), std::string::npos);
  EXPECT_EQ(lines[0].find("secret-admin"), std::string::npos);
  // The query is never logged: a client may put a key there.
  EXPECT_NE(lines[1].find("GET /missing?... 404"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[1].find("secret-admin"), std::string::npos) << lines[1];
}

}  // namespace

namespace {

TEST_F(Routes, SearchesRunWhileModelsAreAdded) {
  context_->limits.body.max_bytes = 8 << 20;
  start();
  create_collection("tosca");
  const std::vector<std::string> names = {"cat0", "horse0", "dog0", "wolf0", "centaur0", "david0"};
  std::vector<std::string> meshes;
  for (const auto& n : names) meshes.push_back(read_file(kMeshes + n + ".off"));
  {
    auto c = client();
    auto r = c.Post("/v1/collections/tosca/models?id=first&format=off", meshes[0],
                    "application/octet-stream");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 201) << r->body;
  }
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  threads.emplace_back([&] {
    auto c = client();
    for (std::size_t i = 1; i < names.size(); ++i) {
      auto r = c.Post("/v1/collections/tosca/models?format=off&id=" + names[i], meshes[i],
                      "application/octet-stream");
      if (!r || r->status != 201) ++failures;
    }
  });
  for (int t = 0; t < 3; ++t) {
    threads.emplace_back([&, t] {
      auto c = client();
      for (int i = 0; i < 3; ++i) {
        auto r = c.Post("/v1/collections/tosca/search?k=3&format=off", meshes[(t + i) % 6],
                        "application/octet-stream");
        if (!r || r->status != 200) {
          ++failures;
          continue;
        }
        // Every result is a model that exists, whatever the snapshot the search saw.
        for (const auto& result : json::parse(r->body)["results"])
          if (result["id"] != "first" &&
              std::find(names.begin(), names.end(), result["id"]) == names.end())
            ++failures;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(failures, 0);
  auto c = client();
  auto list = c.Get("/v1/collections/tosca/models");
  ASSERT_TRUE(list);
  EXPECT_EQ(json::parse(list->body)["total"], 6);
}

}  // namespace
