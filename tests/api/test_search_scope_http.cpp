// Searching like a search engine, against the real daemon: ?offset= pages through the ranking,
// ?label= and ?filter=key:value (a payload's top-level member) narrow the models ranked before the
// top k, so that a filtered answer is exactly the unfiltered ranking with the others taken out;
// payloads are given at upload or by PATCH, returned with the model and its results, refused when
// they are not a JSON object or too large (the index unchanged), and kept across a restart.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "api/url_text.h"
#include "core/evaluation/part_cutting.h"
#include "core/geodesics/fast_marching.h"
#include "core/mesh/mesh_writing.h"
#include "core/pipeline/mesh_analysis.h"
#include "support/http_api_fixture.h"
#include "support/shapes.h"

namespace {

using namespace reebdex::testing;
using nlohmann::json;

class SearchScope : public HttpApi {
 protected:
  json search(httplib::Client& c, const std::string& query, const std::string& parameters) {
    auto r = c.Post("/v1/collections/tosca/search?format=off&" + parameters, bearer(kSearchKey),
                    mesh(query), "application/octet-stream");
    EXPECT_TRUE(r);
    if (!r) return {};
    EXPECT_EQ(r->status, 200) << parameters << ": " << r->body;
    return body_json(r);
  }

  static std::vector<std::string> ids(const json& answer) {
    std::vector<std::string> out;
    for (const json& r : answer["results"]) out.push_back(r["id"]);
    return out;
  }

  // The unfiltered ranking of every model, with those `keep` refuses taken out, first k.
  template <class Keep>
  static std::vector<std::string> filtered(const json& everything, Keep keep, std::size_t k) {
    std::vector<std::string> out;
    for (const json& r : everything["results"])
      if (out.size() < k && keep(r)) out.push_back(r["id"]);
    return out;
  }

  void set_payload(httplib::Client& c, const std::string& id, const json& payload) {
    auto r = c.Patch("/v1/collections/tosca/models/" + id, bearer(kAdminKey),
                     json{{"payload", payload}}.dump(), "application/json");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 200) << r->body;
    EXPECT_EQ(body_json(r)["payload"], payload.is_null() ? json::object() : payload);
  }
};

TEST_F(SearchScope, OffsetPagesThroughTheRankingBitForBit) {
  auto daemon = start();
  auto c = client(*daemon);
  index_animals(*c);
  const json all = search(*c, "cat2", "k=12");
  ASSERT_EQ(all["results"].size(), 12u);
  for (const auto& [offset, k] :
       std::vector<std::pair<int, int>>{{0, 3}, {2, 4}, {9, 3}, {10, 5}}) {
    const json page =
        search(*c, "cat2", "k=" + std::to_string(k) + "&offset=" + std::to_string(offset));
    EXPECT_EQ(page["offset"], offset);
    const std::size_t expected = std::min<std::size_t>(std::size_t(k), 12 - std::size_t(offset));
    ASSERT_EQ(page["results"].size(), expected) << offset;
    for (std::size_t i = 0; i < expected; ++i) {
      EXPECT_EQ(page["results"][i]["id"], all["results"][std::size_t(offset) + i]["id"]);
      EXPECT_EQ(page["results"][i]["distance"],
                all["results"][std::size_t(offset) + i]["distance"]);
    }
  }
  const json past = search(*c, "cat2", "k=3&offset=12");
  EXPECT_TRUE(past["results"].empty());
  auto too_deep = c->Post("/v1/collections/tosca/search?format=off&offset=10001",
                          bearer(kSearchKey), mesh("cat2"), "application/octet-stream");
  ASSERT_TRUE(too_deep);
  EXPECT_EQ(too_deep->status, 400);
  EXPECT_EQ(error_code(too_deep), "invalid_parameter");
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

TEST_F(SearchScope, LabelsFilterBeforeTheTopKAndStayExact) {
  auto daemon = start();
  auto c = client(*daemon);
  index_animals(*c);
  const json all = search(*c, "dog2", "k=12");
  const auto horse_or_david = [](const json& r) {
    return r["label"] == "horse" || r["label"] == "david";
  };
  const json answer = search(*c, "dog2", "k=4&label=horse&label=david");
  EXPECT_EQ(ids(answer), filtered(all, horse_or_david, 4));
  ASSERT_EQ(answer["results"].size(), 4u);  // not the few horses of an unfiltered top 4
  const json one = search(*c, "dog2", "k=10&label=centaur");
  const std::vector<std::string> centaurs = ids(one);
  EXPECT_EQ(std::set<std::string>(centaurs.begin(), centaurs.end()),
            (std::set<std::string>{"centaur0", "centaur1"}));
  EXPECT_TRUE(search(*c, "dog2", "label=unicorn")["results"].empty());

  // The same for a stored model's neighbours, which never include itself.
  auto similar = c->Get("/v1/collections/tosca/models/cat0/similar?k=5&label=cat&label=dog",
                        bearer(kSearchKey));
  ASSERT_TRUE(similar);
  ASSERT_EQ(similar->status, 200);
  std::set<std::string> got;
  const json answer_of_similar = body_json(similar);  // held: a temporary's member would dangle
  for (const json& r : answer_of_similar["results"]) got.insert(r["id"]);
  EXPECT_EQ(got, (std::set<std::string>{"cat1", "cat4", "dog0", "dog1"}));
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

TEST_F(SearchScope, PayloadsAreStoredReturnedFilteredAndKept) {
  auto daemon = start();
  auto c = client(*daemon);
  index_animals(*c);
  // At upload, as a query parameter; then by PATCH.
  const json cat3 = {{"shop", "north"}, {"price", 3}, {"tags", {"small"}}};
  auto put = c->Put("/v1/collections/tosca/models/cat3?format=off&label=cat&payload=" +
                        reebdex::percent_encode_segment(cat3.dump()),
                    bearer(kAdminKey), mesh("cat3"), "application/octet-stream");
  ASSERT_TRUE(put);
  ASSERT_EQ(put->status, 201) << put->body;
  EXPECT_EQ(body_json(put)["payload"], cat3);
  set_payload(*c, "horse0", {{"shop", "south"}, {"price", 4}});
  set_payload(*c, "dog0", {{"shop", "south"}, {"price", "4"}});
  set_payload(*c, "david0", {{"shop", "south"}});
  set_payload(*c, "david0", nullptr);  // removed again

  auto got = c->Get("/v1/collections/tosca/models/cat3", bearer(kSearchKey));
  ASSERT_TRUE(got);
  EXPECT_EQ(body_json(got)["payload"], cat3);

  const json all = search(*c, "cat2", "k=13");
  const auto in_south = [](const json& r) { return r["payload"].value("shop", "") == "south"; };
  const json south = search(*c, "cat2", "k=5&filter=shop:south");
  EXPECT_EQ(ids(south), filtered(all, in_south, 5));
  EXPECT_EQ(ids(south).size(), 2u);
  for (const json& r : south["results"]) EXPECT_EQ(r["payload"]["shop"], "south");
  // A number matches as JSON writes it, and so does a string of the same text.
  const std::vector<std::string> priced_ids = ids(search(*c, "cat2", "filter=price:4"));
  const std::set<std::string> priced(priced_ids.begin(), priced_ids.end());
  EXPECT_EQ(priced, (std::set<std::string>{"horse0", "dog0"}));
  EXPECT_EQ(ids(search(*c, "cat2", "filter=shop:north&filter=price:3")),
            std::vector<std::string>{"cat3"});
  EXPECT_TRUE(search(*c, "cat2", "filter=shop:north&label=horse")["results"].empty());
  EXPECT_TRUE(search(*c, "cat2", "filter=tags:small")["results"].empty());  // arrays: not filtered

  // Refusals leave the index as it was: not an object, over the cap (sent as a multipart field:
  // in a URL it would be over the request line's limit), and a PATCH body that is no JSON.
  const std::string big = json{{"big", std::string(17 * 1024, 'x')}}.dump();
  for (const std::string& bad : {std::string("[1,2]"), big}) {
    auto r = c->Patch("/v1/collections/tosca/models/cat0", bearer(kAdminKey),
                      R"({"payload":)" + bad + "}", "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << bad.substr(0, 20);
    EXPECT_EQ(error_code(r), "invalid_payload");
    const httplib::MultipartFormDataItems form = {{"mesh", mesh("cat0"), "cat0.off", ""},
                                                  {"payload", bad, "", ""}};
    auto upload = c->Put("/v1/collections/tosca/models/cat0", bearer(kAdminKey), form);
    ASSERT_TRUE(upload);
    EXPECT_EQ(error_code(upload), "invalid_payload") << upload->body;
  }
  auto broken = c->Put("/v1/collections/tosca/models/cat0?format=off&payload=" +
                           reebdex::percent_encode_segment("{\"a\":"),
                       bearer(kAdminKey), mesh("cat0"), "application/octet-stream");
  ASSERT_TRUE(broken);
  EXPECT_EQ(error_code(broken), "invalid_payload") << broken->body;
  auto not_json = c->Patch("/v1/collections/tosca/models/cat0", bearer(kAdminKey),
                           R"({"payload":{"a":)", "application/json");
  ASSERT_TRUE(not_json);
  EXPECT_EQ(error_code(not_json), "invalid_json");
  auto unchanged = c->Get("/v1/collections/tosca/models/cat0", bearer(kSearchKey));
  ASSERT_TRUE(unchanged);
  EXPECT_EQ(body_json(unchanged)["payload"], json::object());
  auto no_colon = c->Post("/v1/collections/tosca/search?format=off&filter=shop", bearer(kSearchKey),
                          mesh("cat2"), "application/octet-stream");
  ASSERT_TRUE(no_colon);
  EXPECT_EQ(error_code(no_colon), "invalid_parameter");
  auto unknown = c->Patch("/v1/collections/tosca/models/nope", bearer(kAdminKey),
                          R"({"payload":{}})", "application/json");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(error_code(unknown), "model_not_found");
  auto search_key = c->Patch("/v1/collections/tosca/models/cat0", bearer(kSearchKey),
                             R"({"payload":{}})", "application/json");
  ASSERT_TRUE(search_key);
  EXPECT_EQ(search_key->status, 403);
  // A replacing upload without a payload keeps the one stored.
  auto replace = c->Put("/v1/collections/tosca/models/cat3?format=off&label=cat", bearer(kAdminKey),
                        mesh("cat3"), "application/octet-stream");
  ASSERT_TRUE(replace && replace->status == 200);
  EXPECT_EQ(body_json(replace)["payload"], cat3);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();

  auto again = start();
  auto d = client(*again);
  EXPECT_EQ(ids(search(*d, "cat2", "k=5&filter=shop:south")), ids(south));
  auto kept = d->Get("/v1/collections/tosca/models/dog0", bearer(kSearchKey));
  ASSERT_TRUE(kept);
  EXPECT_EQ(body_json(kept)["payload"], (json{{"shop", "south"}, {"price", "4"}}));
  EXPECT_EQ(again->stop(), 0) << again->log();
}

// Found in review: a payload nested 100,000 deep took the daemon's stack (writing it back out
// recurses a level at a time). Now refused by PATCH and by upload, and the daemon answers on.
TEST_F(SearchScope, ADeeplyNestedPayloadIsRefusedNotACrash) {
  auto daemon = start();
  auto c = client(*daemon);
  index_animals(*c);
  const std::string deep = "{\"a\":" + std::string(100000, '[') + std::string(100000, ']') + "}";
  auto patched = c->Patch("/v1/collections/tosca/models/cat0", bearer(kAdminKey),
                          "{\"payload\":" + deep + "}", "application/json");
  ASSERT_TRUE(patched);
  EXPECT_EQ(patched->status, 400);
  EXPECT_EQ(error_code(patched), "invalid_payload");
  const std::string upload_deep =
      "{\"a\":" + std::string(20000, '[') + std::string(20000, ']') + "}";
  const httplib::MultipartFormDataItems form = {{"mesh", mesh("cat0"), "cat0.off", ""},
                                                {"payload", upload_deep, "", ""}};
  auto uploaded = c->Put("/v1/collections/tosca/models/cat0", bearer(kAdminKey), form);
  ASSERT_TRUE(uploaded);
  EXPECT_EQ(error_code(uploaded), "invalid_payload");
  // 32 deep is allowed, 33 is not.
  const auto nested = [](int depth) {
    return std::string(std::size_t(depth - 1), '[') + std::string(std::size_t(depth - 1), ']');
  };
  auto ok = c->Patch("/v1/collections/tosca/models/cat0", bearer(kAdminKey),
                     "{\"payload\":{\"a\":" + nested(32) + "}}", "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body;
  auto over = c->Patch("/v1/collections/tosca/models/cat0", bearer(kAdminKey),
                       "{\"payload\":{\"a\":" + nested(33) + "}}", "application/json");
  ASSERT_TRUE(over);
  EXPECT_EQ(error_code(over), "invalid_payload");
  auto health = c->Get("/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

}  // namespace

namespace {

// A part as a user would send it: cat0 cut open at 40 % of its geodesic diameter around its first
// feature point (reebdex cut-parts' cut), as OFF text.
std::string open_part(const std::string& name) {
  auto whole =
      reebdex::analyse_mesh_bytes(reebdex::testing::tosca_mesh(name), reebdex::MeshFormat::off);
  EXPECT_TRUE(whole);
  const reebdex::TriangleMesh& mesh = whole->clean.mesh;
  const int tip = whole->signature.feature_points.vertices[0];
  const int centres[] = {tip};
  return reebdex::off_text(reebdex::cut_part(mesh, reebdex::geodesic_distances(mesh, centres), tip,
                                             0.4 * whole->signature.feature_points.diameter));
}

// ?mode=partial: the open part is analysed as one (its cut capped, not wrapped or refused), the
// answer says the mode, the nearest model is of the part's class (its source, cat0, is in the
// collection) and matches it somewhere, and every result's matches name real charts of that
// model, whose stored charts show their nodes. ?mode= of another value is refused; similar takes
// the mode too.
TEST_F(SearchScope, APartialSearchAcceptsAnOpenPartAndNamesTheModelChartsItMatched) {
  auto daemon = start();
  auto c = client(*daemon);
  index_animals(*c);
  const std::string part = open_part("cat0");
  auto r = c->Post("/v1/collections/tosca/search?format=off&mode=partial&k=5", bearer(kSearchKey),
                   part, "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json answer = body_json(r);
  EXPECT_EQ(answer["mode"], "partial");
  // Ranked by the charts alone: no weights (docs/api.md, Ranking terms and weights).
  EXPECT_TRUE(answer.contains("weights"));
  EXPECT_TRUE(answer["weights"].is_null());
  bool capped = false;
  for (const json& repair : answer["query"]["repairs"]) {
    capped |= repair["kind"] == "filled_holes";
    EXPECT_NE(repair["kind"], "wrapped");
  }
  EXPECT_TRUE(capped) << answer["query"].dump();
  ASSERT_EQ(answer["results"].size(), 5u);
  EXPECT_EQ(answer["results"][0]["label"], "cat") << answer["results"].dump();
  for (const json& result : answer["results"]) {
    const std::string id = result["id"];
    auto charts = c->Get("/v1/collections/tosca/models/" + id, bearer(kSearchKey));
    ASSERT_TRUE(charts);
    ASSERT_EQ(charts->status, 200) << charts->body;
    std::set<int> chart_ids;
    const json model = body_json(charts);
    for (const json& chart : model["charts"]) {
      chart_ids.insert(chart["id"].get<int>());
      ASSERT_TRUE(chart["nodes"].is_array()) << chart.dump();  // stored since schema 7
      EXPECT_EQ(chart["nodes"].size(), 2u);
    }
    // The nearest contains the part somewhere; a far one may match nothing (all left over).
    if (&result == &answer["results"][0]) {
      EXPECT_FALSE(result["matches"].empty()) << id;
    }
    for (const json& m : result["matches"])
      EXPECT_TRUE(chart_ids.count(m["model_chart"].get<int>())) << m.dump() << " of " << id;
  }
  // The same part in global mode is ranked by the collection's distance: another ranking.
  auto global = c->Post("/v1/collections/tosca/search?format=off&k=5", bearer(kSearchKey), part,
                        "application/octet-stream");
  ASSERT_TRUE(global);
  ASSERT_EQ(global->status, 200) << global->body;
  EXPECT_EQ(body_json(global)["mode"], "global");
  EXPECT_NE(body_json(global)["results"][0]["distance"], answer["results"][0]["distance"]);

  auto bad = c->Post("/v1/collections/tosca/search?format=off&mode=part", bearer(kSearchKey), part,
                     "application/octet-stream");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(body_json(bad)["error"]["code"], "invalid_parameter");
  auto similar =
      c->Get("/v1/collections/tosca/models/cat1/similar?mode=partial&k=3", bearer(kSearchKey));
  ASSERT_TRUE(similar);
  ASSERT_EQ(similar->status, 200) << similar->body;
  const json similar_answer = body_json(similar);
  EXPECT_EQ(similar_answer["mode"], "partial");
  EXPECT_TRUE(similar_answer["weights"].is_null());
  EXPECT_EQ(similar_answer["results"].size(), 3u);
  for (const json& result : similar_answer["results"]) EXPECT_NE(result["id"], "cat1");
}

}  // namespace

namespace {

// A ball with 60 needles, far apart: 60 tips, about 160 Reeb charts, nothing a part is.
std::string sea_urchin() {
  reebdex::TriangleMesh ball = reebdex::shapes::icosphere(3);
  std::vector<int> tips = {0};
  std::vector<double> nearest(ball.positions.size(), 1e9);
  while (tips.size() < 60) {
    const reebdex::Vec3 t = ball.positions[std::size_t(tips.back())];
    int farthest = 0;
    for (std::size_t v = 0; v < ball.positions.size(); ++v) {
      nearest[v] = std::min(nearest[v], reebdex::norm(ball.positions[v] - t));
      if (nearest[v] > nearest[std::size_t(farthest)]) farthest = int(v);
    }
    tips.push_back(farthest);
  }
  for (int v : tips) ball.positions[std::size_t(v)] = ball.positions[std::size_t(v)] * 2.0;
  return reebdex::off_text(ball);
}

// A partial query of more than 64 charts is refused before ranking (422 part_too_complex), by
// search and by similar alike; the same mesh searched globally is ranked.
TEST_F(SearchScope, APartialQueryOfTooManyChartsIsRefusedBeforeRanking) {
  auto daemon = start();
  auto c = client(*daemon);
  index_animals(*c);
  const std::string urchin = sea_urchin();
  auto r = c->Post("/v1/collections/tosca/search?format=off&mode=partial", bearer(kSearchKey),
                   urchin, "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422) << r->body;
  EXPECT_EQ(body_json(r)["error"]["code"], "part_too_complex");
  auto global = c->Post("/v1/collections/tosca/search?format=off", bearer(kSearchKey), urchin,
                        "application/octet-stream");
  ASSERT_TRUE(global);
  EXPECT_EQ(global->status, 200) << global->body;
  auto put = c->Put("/v1/collections/tosca/models/urchin?format=off", bearer(kAdminKey), urchin,
                    "application/octet-stream");
  ASSERT_TRUE(put);
  ASSERT_EQ(put->status, 201) << put->body;
  auto similar =
      c->Get("/v1/collections/tosca/models/urchin/similar?mode=partial", bearer(kSearchKey));
  ASSERT_TRUE(similar);
  EXPECT_EQ(similar->status, 422) << similar->body;
  EXPECT_EQ(body_json(similar)["error"]["code"], "part_too_complex");
}

}  // namespace
