// What the web page needs from the daemon, on the real `reebdex serve` over real TOSCA meshes:
// GET .../models/{id}/charts (the analysed mesh, each triangle's chart, the charts the index
// holds), ?geometry=1 on search and signatures, and the page's files at / and /web/{file}
// (open without a key, content types, no way out of the web root, JSON 404 when unbuilt).
#include <gtest/gtest.h>
#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "support/http_testing.h"

namespace {

using nlohmann::json;
using reebdex::testing::bearer;
using reebdex::testing::body_json;
using reebdex::testing::Daemon;
using reebdex::testing::error_code;
using reebdex::testing::TempDir;
using reebdex::testing::tosca_mesh;

const std::string kAdminKey = "admin-key-for-web-tests-0123456789";
const std::string kSearchKey = "search-key-for-web-tests-987654321";

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A daemon with keys over an empty index, serving `web_root`.
class WebRoutes : public ::testing::Test {
 protected:
  void start(const std::string& web_root) {
    daemon_ =
        std::make_unique<Daemon>(std::vector<std::string>{"--db", dir_.file("index.db"), "--listen",
                                                          "127.0.0.1:0", "--web-root", web_root},
                                 dir_.file("daemon.log"),
                                 std::vector<std::string>{"REEBDEX_ADMIN_KEY=" + kAdminKey,
                                                          "REEBDEX_SEARCH_KEY=" + kSearchKey});
    ASSERT_GT(daemon_->port(), 0);
    client_ = std::make_unique<httplib::Client>("127.0.0.1", daemon_->port());
    client_->set_read_timeout(60, 0);
  }
  // No page; collection "tosca" with these TOSCA meshes, each labelled by its class (the name
  // without its pose number).
  void start_with_tosca(const std::vector<std::string>& names) {
    start(dir_.file("no-web"));
    auto created = client_->Post("/v1/collections", bearer(kAdminKey), R"({"name":"tosca"})",
                                 "application/json");
    ASSERT_EQ(created->status, 201);
    for (const std::string& id : names) {
      const std::string label = id.substr(0, id.find_first_of("0123456789"));
      auto r = client_->Post("/v1/collections/tosca/models?format=off&id=" + id + "&label=" + label,
                             bearer(kAdminKey), tosca_mesh(id), "application/octet-stream");
      ASSERT_TRUE(r);
      ASSERT_EQ(r->status, 201) << r->body;
    }
  }

  TempDir dir_{"reebdex-web"};
  std::unique_ptr<Daemon> daemon_;
  std::unique_ptr<httplib::Client> client_;
};

// The geometry is self-consistent: sizes, indices in range, every chart drawn by some triangle.
void expect_geometry(const json& g, int vertices, int faces, const json& charts) {
  ASSERT_TRUE(g.is_object());
  EXPECT_EQ(g["positions"].size(), std::size_t(3 * vertices));
  ASSERT_EQ(g["triangles"].size(), std::size_t(3 * faces));
  ASSERT_EQ(g["face_charts"].size(), std::size_t(faces));
  ASSERT_EQ(g["chart_types"].size(), charts.size());
  for (std::size_t c = 0; c < charts.size(); ++c) EXPECT_EQ(g["chart_types"][c], charts[c]["type"]);
  for (const json& v : g["triangles"]) EXPECT_TRUE(v.get<int>() >= 0 && v.get<int>() < vertices);
  std::set<int> drawn;
  for (const json& c : g["face_charts"]) drawn.insert(c.get<int>());
  EXPECT_EQ(drawn.size(), charts.size());
  EXPECT_EQ(*drawn.begin(), 0);
  EXPECT_EQ(*drawn.rbegin(), int(charts.size()) - 1);
}

TEST_F(WebRoutes, StoredModelChartsAreTheIndexedOnesWithTheirGeometry) {
  start_with_tosca({"cat0", "horse0"});
  auto r = client_->Get("/v1/collections/tosca/models/cat0/charts", bearer(kSearchKey));
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json a = body_json(r);
  EXPECT_EQ(a["id"], "cat0");
  EXPECT_EQ(a["label"], "cat");
  EXPECT_FALSE(a.contains("matches_index")) << "the charts are always the index's now";
  const json stored =
      body_json(client_->Get("/v1/collections/tosca/models/cat0", bearer(kSearchKey)));
  ASSERT_EQ(a["charts"].size(), stored["charts"].size());
  for (std::size_t c = 0; c < stored["charts"].size(); ++c) {
    EXPECT_EQ(a["charts"][c]["type"], stored["charts"][c]["type"]) << c;
    EXPECT_NEAR(a["charts"][c]["area_ratio"].get<double>(),
                stored["charts"][c]["area_ratio"].get<double>(), 1e-6);
  }
  EXPECT_EQ(a["reeb_graph"]["arcs"].size(), a["charts"].size());
  expect_geometry(a["geometry"], a["vertices"], a["faces"], a["charts"]);

  EXPECT_EQ(
      error_code(client_->Get("/v1/collections/tosca/models/nope/charts", bearer(kSearchKey))),
      "model_not_found");
  EXPECT_EQ(client_->Get("/v1/collections/tosca/models/cat0/charts")->status, 401);

  // A browser's Accept-Encoding gets the large answer uncompressed: cpp-httplib's brotli takes
  // seconds on it.
  httplib::Headers browser = bearer(kSearchKey);
  browser.emplace("Accept-Encoding", "gzip, deflate, br");
  auto plain = client_->Get("/v1/collections/tosca/models/cat0/charts", browser);
  ASSERT_EQ(plain->status, 200);
  EXPECT_FALSE(plain->has_header("Content-Encoding"));
  EXPECT_EQ(body_json(plain)["geometry"], a["geometry"]);  // (timings differ)
}

TEST_F(WebRoutes, SearchAndSignaturesAddTheQueryGeometryOnRequest) {
  start_with_tosca({"cat0"});
  auto plain = client_->Post("/v1/collections/tosca/search?format=off", bearer(kSearchKey),
                             tosca_mesh("cat3"), "application/octet-stream");
  ASSERT_EQ(plain->status, 200) << plain->body;
  EXPECT_FALSE(body_json(plain)["query"].contains("geometry"));
  auto r = client_->Post("/v1/collections/tosca/search?format=off&geometry=1", bearer(kSearchKey),
                         tosca_mesh("cat3"), "application/octet-stream");
  ASSERT_EQ(r->status, 200) << r->body;
  const json s = body_json(r);
  const json sig =
      body_json(client_->Post("/v1/signatures?format=off&geometry=true", bearer(kSearchKey),
                              tosca_mesh("cat3"), "application/octet-stream"));
  expect_geometry(s["query"]["geometry"], s["query"]["vertices"], s["query"]["faces"],
                  sig["charts"]);
  EXPECT_EQ(sig["geometry"], s["query"]["geometry"]);
  // Match ids refer to charts of the two geometries.
  const json model =
      body_json(client_->Get("/v1/collections/tosca/models/cat0/charts", bearer(kSearchKey)));
  for (const json& m : s["results"][0]["matches"]) {
    EXPECT_LT(m["query_chart"].get<std::size_t>(), sig["charts"].size());
    EXPECT_EQ(sig["charts"][m["query_chart"].get<int>()]["type"],
              model["charts"][m["model_chart"].get<int>()]["type"]);
  }
}

TEST_F(WebRoutes, ThePageAndItsFilesAreServedWithoutAKey) {
  const auto web = dir_.path() / "web";
  std::filesystem::create_directories(web);
  write_file(web / "index.html", "<!doctype html><title>reebdex</title>");
  write_file(web / "app.js", "console.log(1);");
  write_file(web / "style.css", "body{}");
  write_file(dir_.path() / "secret.txt", "not for the web");
  start(web.string());
  auto page = client_->Get("/");
  ASSERT_EQ(page->status, 200);
  EXPECT_EQ(page->body, "<!doctype html><title>reebdex</title>");
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  auto script = client_->Get("/web/app.js");
  ASSERT_EQ(script->status, 200);
  EXPECT_EQ(script->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(client_->Get("/web/style.css")->get_header_value("Content-Type"),
            "text/css; charset=utf-8");
  EXPECT_EQ(error_code(client_->Get("/web/missing.js")), "web_file_not_found");
  EXPECT_EQ(client_->Get("/web/missing.js")->status, 404);
  EXPECT_EQ(error_code(client_->Get("/web/..%2Fsecret.txt")), "invalid_path");
  EXPECT_EQ(error_code(client_->Get("/web/..")), "web_file_not_found");
  EXPECT_EQ(error_code(client_->Get("/web/.hidden")), "web_file_not_found");
  EXPECT_EQ(client_->Get("/web/../secret.txt")->body.find("not for the web"), std::string::npos);
}

TEST_F(WebRoutes, AnUnbuiltPageIsAClearJson404) {
  start(dir_.file("no-web"));
  auto r = client_->Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  EXPECT_EQ(error_code(r), "web_page_not_built");
  EXPECT_NE(body_json(r)["error"]["message"].get<std::string>().find("scripts/build"),
            std::string::npos);
  EXPECT_EQ(error_code(client_->Get("/web/app.js")), "web_page_not_built");
}

}  // namespace
