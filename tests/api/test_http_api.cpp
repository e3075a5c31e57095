// The daemon as its users meet it: the real `reebdex serve` started as a child process on a free
// port, driven over HTTP with cpp-httplib's client. TOSCA meshes are indexed and searched with
// poses held back; paging, replacing, deleting, errors and body limits are checked. Keys are in
// test_http_keys, restarts, snapshots, metrics and SIGTERM in test_http_operations.
#include <gtest/gtest.h>
#include <httplib.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "support/http_api_fixture.h"

namespace {

using namespace reebdex::testing;
using nlohmann::json;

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
    // The default ranking, auto, says what it ranked with: the rigid weight the collection's
    // term agreement chose, measured on its 12 models (docs/api.md, Ranking terms and weights).
    const json& weights = j["weights"];
    EXPECT_EQ(weights["spectral_weight"], 0.95);
    EXPECT_EQ(weights["measured_at_models"], 12);
    EXPECT_EQ(weights["agreement"]["models"], 12);
    // Fewer than the agreement's minimum: not measured, counted as even (half of 0.9).
    EXPECT_EQ(weights["agreement"]["minimum"], 20);
    const double rw = weights["rigid_weight"];
    EXPECT_EQ(rw, 0.45);
    double previous = -1;
    for (const auto& result : j["results"]) {
      for (const char* key : {"id", "label", "distance", "rcu", "spectral", "rigid", "matches"})
        EXPECT_TRUE(result.contains(key)) << key;
      // It fuses its three parts, all given (docs/matching.md).
      const double rcu = result["rcu"], spectral = result["spectral"], rigid = result["rigid"];
      const double intrinsic = std::pow(rcu, 0.05) * std::pow(spectral, 0.95);
      EXPECT_NEAR(result["distance"].get<double>(),
                  std::pow(intrinsic, 1 - rw) * std::pow(rigid, rw), 1e-9);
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

  // The analysis of an upload gives its spectrum: 20 eigenvalues, ascending, and its time.
  {
    auto r = c->Post("/v1/signatures?format=off", bearer(kSearchKey), mesh("cat2"),
                     "application/octet-stream");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    const json j = body_json(r);
    const auto spectrum = j["spectrum"].get<std::vector<double>>();
    ASSERT_EQ(spectrum.size(), 20u);
    EXPECT_GT(spectrum.front(), 0);
    EXPECT_TRUE(std::is_sorted(spectrum.begin(), spectrum.end()));
    EXPECT_GT(j["timings_ms"]["spectrum"].get<double>(), 0);
    // And its rigid terms, raw like the spectrum: 486 panorama values and 64 D2 bins.
    EXPECT_EQ(j["rigid"]["version"], 1);
    EXPECT_EQ(j["rigid"]["size"], 486);
    EXPECT_EQ(j["rigid"]["panorama"].size(), 486u);
    EXPECT_EQ(j["rigid"]["d2"].size(), 64u);
    EXPECT_GT(j["timings_ms"]["rigid"].get<double>(), 0);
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
  EXPECT_EQ(s["weights"]["measured_at_models"], 12);
  for (const auto& r : s["results"]) EXPECT_GE(r["rigid"].get<double>(), 0);

  // The collection says how it ranks, with the weights its searches use now.
  {
    auto got = c->Get("/v1/collections/tosca", bearer(kSearchKey));
    ASSERT_TRUE(got);
    ASSERT_EQ(got->status, 200) << got->body;
    const json g = body_json(got);
    EXPECT_EQ(g["ranking"], "auto");
    EXPECT_EQ(g["settings"]["ranking"], "auto");
    EXPECT_EQ(g["term_weights"]["rigid_weight"], s["weights"]["rigid_weight"]);
    EXPECT_EQ(g["term_weights"]["measured_at_models"], 12);
    for (const char* key : {"intrinsic", "extrinsic"}) {
      EXPECT_GE(g["term_weights"]["agreement"][key].get<double>(), 0) << key;
      EXPECT_LE(g["term_weights"]["agreement"][key].get<double>(), 1) << key;
    }
  }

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
  EXPECT_FALSE(m["charts"][0].contains("signature"));  // only when asked for
  auto with_signatures =
      c->Get("/v1/collections/tosca/models/dog1?signatures=1", bearer(kSearchKey));
  ASSERT_TRUE(with_signatures);
  EXPECT_EQ(body_json(with_signatures)["charts"][0]["signature"].size(), 64u);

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
  // Strict repair, so that an open mesh is refused (auto would wrap it).
  auto daemon = start({"--max-body", "64k", "--max-vertices", "4000", "--repair", "strict"});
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

}  // namespace
