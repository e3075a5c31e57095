// Collection settings through the real daemon: POST /v1/collections takes them (omitted ones
// are the daemon's defaults, written down), GET returns them, searches use them, PATCH
// reindexes with them (a refusal changes nothing), and bad ones are 400 invalid_setting naming
// the setting, with nothing created.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>

#include "support/http_api_fixture.h"
#include "support/index_fingerprint.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

class CollectionSettingsHttp : public HttpApi {
 protected:
  httplib::Result post_collection(httplib::Client& c, const json& body) {
    return c.Post("/v1/collections", bearer(kAdminKey), body.dump(), "application/json");
  }
  httplib::Result patch(httplib::Client& c, const std::string& collection, const json& body) {
    return c.Patch("/v1/collections/" + collection, bearer(kAdminKey), body.dump(),
                   "application/json");
  }
  json get(httplib::Client& c, const std::string& path) {
    auto r = c.Get(path, bearer(kSearchKey));
    EXPECT_TRUE(r && r->status == 200) << path << ": " << (r ? r->body : "no answer");
    return r ? json::parse(r->body) : json();
  }
  std::size_t search_charts(httplib::Client& c, const std::string& collection,
                            const std::string& name) {
    auto r = c.Post("/v1/collections/" + collection + "/search?format=off&k=1", bearer(kSearchKey),
                    mesh(name), "application/octet-stream");
    EXPECT_TRUE(r && r->status == 200) << (r ? r->body : "no answer");
    if (!r || r->status != 200) return 0;
    const json answer = json::parse(r->body);
    EXPECT_EQ(answer["results"][0]["id"], name);
    EXPECT_EQ(answer["results"][0]["distance"], 0.0) << "query and models analysed alike";
    return answer["query"]["charts"].get<std::size_t>();
  }
};

TEST_F(CollectionSettingsHttp, SettingsGoInComeBackAndAreUsedByEverySearch) {
  auto daemon = start({"--persistence", "0.25"});  // the daemon's default for new collections
  auto c = client(*daemon);
  auto r = post_collection(*c, {{"name", "given"}, {"settings", {{"persistence", 0.07}}}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(json::parse(r->body)["settings"]["persistence"], 0.07);
  create_collection(*c, "defaults");
  const json defaults = get(*c, "/v1/collections/defaults");
  EXPECT_EQ(defaults["settings"]["persistence"], 0.25);
  EXPECT_EQ(defaults["settings"]["chart_metric"], "log");
  EXPECT_EQ(defaults["settings"]["area_weight"], true);
  EXPECT_EQ(defaults["settings"]["signature_version"], 2);
  // GET's settings may be given back as they are (a copy of a collection's settings).
  r = post_collection(*c, {{"name", "copy"}, {"settings", defaults["settings"]}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(get(*c, "/v1/collections/copy")["settings"], defaults["settings"]);

  add(*c, "given", "dog0", "dog");
  add(*c, "defaults", "dog0", "dog");
  // dog0 has 21 charts at persistence 0.07 and 11 at 0.25 (README, Defaults and why).
  const std::size_t fine = search_charts(*c, "given", "dog0");
  const std::size_t coarse = search_charts(*c, "defaults", "dog0");
  EXPECT_GT(fine, coarse);
  EXPECT_EQ(get(*c, "/v1/collections/given/models/dog0")["chart_count"], fine);
  EXPECT_EQ(get(*c, "/v1/collections/given/models/dog0/charts")["charts"].size(), fine);

  // After a restart with other defaults, each collection still has its own.
  daemon.reset();
  daemon = start();
  c = client(*daemon);
  EXPECT_EQ(search_charts(*c, "defaults", "dog0"), coarse);
  EXPECT_EQ(get(*c, "/v1/collections/defaults")["settings"]["persistence"], 0.25);
}

TEST_F(CollectionSettingsHttp, PatchReindexesAndARefusalChangesNothing) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "tosca");
  add(*c, "tosca", "dog0", "dog");
  add(*c, "tosca", "cat0", "cat");
  const std::size_t before = search_charts(*c, "tosca", "dog0");

  auto r = patch(*c, "tosca", {{"settings", {{"persistence", 0.25}}}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json patched = json::parse(r->body);
  EXPECT_EQ(patched["settings"]["persistence"], 0.25);
  EXPECT_EQ(patched["reindex"]["models"], 2);
  EXPECT_EQ(patched["reindex"]["changed_settings"], json::array({"persistence"}));
  const std::size_t after = search_charts(*c, "tosca", "dog0");
  EXPECT_LT(after, before);
  EXPECT_EQ(get(*c, "/v1/collections/tosca/models/dog0")["chart_count"], after);

  // A cap the stored meshes exceed: 422, and the collection as it was.
  const json fingerprint = index_fingerprint(*c, bearer(kSearchKey));
  r = patch(*c, "tosca", {{"settings", {{"max_vertices", 100}}}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422) << r->body;
  EXPECT_EQ(json::parse(r->body)["error"]["code"], "reindex_failed");
  EXPECT_EQ(index_fingerprint(*c, bearer(kSearchKey)), fingerprint);
  EXPECT_EQ(get(*c, "/v1/collections/tosca")["settings"]["max_vertices"], 2000000);
  EXPECT_EQ(search_charts(*c, "tosca", "dog0"), after);

  r = patch(*c, "nope", {{"settings", {{"persistence", 0.1}}}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  r = c->Patch("/v1/collections/tosca", bearer(kSearchKey), R"({"settings": {}})",
               "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403) << "a search key may not reindex";
}

TEST_F(CollectionSettingsHttp, BadSettingsAre400InvalidSettingNamingThem) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "kept");
  const json fingerprint = index_fingerprint(*c, bearer(kSearchKey));
  for (const auto& [settings, named] :
       std::vector<std::pair<json, std::string>>{{{{"persistance", 0.1}}, "persistance"},
                                                 {{{"persistence", "0.1"}}, "persistence"},
                                                 {{{"persistence", 0}}, "persistence"},
                                                 {{{"persistence", 2}}, "persistence"},
                                                 {{{"max_vertices", 10.5}}, "max_vertices"},
                                                 {{{"chart_metric", "cosine"}}, "chart_metric"},
                                                 {{{"area_weight", "yes"}}, "area_weight"},
                                                 {{{"signature_version", 1}}, "signature_version"},
                                                 {json::array({1}), "settings"}}) {
    for (const bool create : {true, false}) {
      auto r = create ? post_collection(*c, {{"name", "new"}, {"settings", settings}})
                      : patch(*c, "kept", {{"settings", settings}});
      ASSERT_TRUE(r);
      EXPECT_EQ(r->status, 400) << settings.dump() << ": " << r->body;
      const json error = json::parse(r->body)["error"];
      EXPECT_EQ(error["code"], "invalid_setting") << r->body;
      EXPECT_NE(error["message"].get<std::string>().find(named), std::string::npos) << r->body;
    }
  }
  auto r = patch(*c, "kept", {{"name", "kept"}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400) << "a PATCH without settings";
  EXPECT_EQ(index_fingerprint(*c, bearer(kSearchKey)), fingerprint);
}

}  // namespace
}  // namespace reebdex::testing
