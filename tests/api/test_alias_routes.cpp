// Aliases over HTTP (api/routes/alias_routes.cpp) on the real daemon: an alias reads and searches
// its collection, is repointed atomically (eight clients searching through it while it switches
// see no failed request, each answer wholly from one collection), survives a restart, and every
// refusal has its code: a name taken by the other kind, a missing collection, a collection still
// pointed at, a search key writing, a bad body.
#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>

#include "support/http_api_fixture.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

class AliasRoutes : public HttpApi {
 protected:
  httplib::Result put_alias(httplib::Client& c, const std::string& name, const std::string& to,
                            const std::string& key = kAdminKey) {
    return c.Put("/v1/aliases/" + name, bearer(key), json{{"collection", to}}.dump(),
                 "application/json");
  }
  // v1 and v2 hold the same ids, as a rebuilt collection would; v2 one more.
  void two_versions(httplib::Client& c) {
    for (const char* v : {"v1", "v2"}) {
      create_collection(c, v);
      add(c, v, "cat0", "cat");
      add(c, v, "horse0", "horse");
    }
    add(c, "v2", "dog0", "dog");
  }
};

TEST_F(AliasRoutes, AnAliasReadsAndSearchesItsCollectionAndIsRepointed) {
  auto daemon = start();
  auto c = client(*daemon);
  two_versions(*c);
  auto made = put_alias(*c, "live", "v1");
  ASSERT_TRUE(made);
  EXPECT_EQ(made->status, 201) << made->body;
  EXPECT_EQ(made->get_header_value("Location"), "/v1/aliases/live");
  EXPECT_EQ(body_json(made), (json{{"name", "live"}, {"collection", "v1"}}));

  const auto read = [&](const std::string& path) {
    auto r = c->Get(path, bearer(kSearchKey));
    EXPECT_TRUE(r && r->status == 200) << path << ": " << (r ? r->body : "no response");
    return body_json(r);
  };
  EXPECT_EQ(read("/v1/collections/live")["name"], "v1");
  EXPECT_EQ(read("/v1/collections/live")["models"], 2);
  EXPECT_EQ(read("/v1/collections/live/models")["total"], 2);
  EXPECT_EQ(read("/v1/collections/live/models/cat0")["label"], "cat");
  json similar = read("/v1/collections/live/models/cat0/similar?k=5");
  EXPECT_EQ(similar["collection"], "v1");
  EXPECT_EQ(similar["results"].size(), 1u);
  auto searched = c->Post("/v1/collections/live/search?format=off&k=5", bearer(kSearchKey),
                          mesh("horse5"), "application/octet-stream");
  ASSERT_TRUE(searched);
  ASSERT_EQ(searched->status, 200) << searched->body;
  EXPECT_EQ(body_json(searched)["collection"], "v1");
  EXPECT_EQ(body_json(searched)["results"][0]["id"], "horse0");

  auto moved = put_alias(*c, "live", "v2");
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->status, 200) << moved->body;  // repointed, not made
  EXPECT_EQ(read("/v1/collections/live")["name"], "v2");
  EXPECT_EQ(read("/v1/collections/live/models/cat0/similar?k=5")["results"].size(), 2u);
  EXPECT_EQ(read("/v1/aliases/live")["collection"], "v2");
  EXPECT_EQ(read("/v1/aliases"), (json{{"aliases", {{{"name", "live"}, {"collection", "v2"}}}}}));

  // A model written through the alias goes to the collection it points at.
  auto added = c->Post("/v1/collections/live/models?format=off&id=wolf0&label=wolf",
                       bearer(kAdminKey), mesh("wolf0"), "application/octet-stream");
  ASSERT_TRUE(added);
  EXPECT_EQ(added->status, 201) << added->body;
  EXPECT_EQ(read("/v1/collections/v2")["models"], 4);
  EXPECT_EQ(read("/v1/collections/v1")["models"], 2);

  // Kept across a restart (the aliases table), and deleted.
  daemon.reset();
  daemon = start();
  c = client(*daemon);
  EXPECT_EQ(read("/v1/aliases/live")["collection"], "v2");
  auto gone = c->Delete("/v1/aliases/live", bearer(kAdminKey));
  ASSERT_TRUE(gone);
  EXPECT_EQ(gone->status, 204);
  auto missing = c->Get("/v1/aliases/live", bearer(kSearchKey));
  EXPECT_EQ(missing->status, 404);
  EXPECT_EQ(error_code(missing), "alias_not_found");
  EXPECT_EQ(error_code(c->Get("/v1/collections/live", bearer(kSearchKey))), "collection_not_found");
  EXPECT_EQ(error_code(c->Delete("/v1/aliases/live", bearer(kAdminKey))), "alias_not_found");
}

TEST_F(AliasRoutes, RefusalsHaveTheirCodesAndChangeNothing) {
  auto daemon = start();
  auto c = client(*daemon);
  two_versions(*c);
  ASSERT_EQ(put_alias(*c, "live", "v1")->status, 201);
  const auto expect_refused = [](const httplib::Result& r, int status, const std::string& code) {
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, status) << r->body;
    EXPECT_EQ(error_code(r), code);
  };
  expect_refused(put_alias(*c, "v2", "v1"), 409, "name_in_use");  // a collection's name
  expect_refused(c->Post("/v1/collections", bearer(kAdminKey), json{{"name", "live"}}.dump(),
                         "application/json"),
                 409, "name_in_use");
  expect_refused(put_alias(*c, "other", "absent"), 404, "collection_not_found");
  expect_refused(put_alias(*c, "other", "live"), 404, "collection_not_found");  // no alias chains
  expect_refused(c->Delete("/v1/collections/v1", bearer(kAdminKey)), 409, "collection_aliased");
  expect_refused(put_alias(*c, "live", "v2", kSearchKey), 403, "forbidden");
  expect_refused(c->Put("/v1/aliases/live", bearer(kAdminKey), "[1]", "application/json"), 400,
                 "invalid_json");
  expect_refused(
      c->Put("/v1/aliases/live", bearer(kAdminKey), R"({"collection": 3})", "application/json"),
      400, "invalid_name");
  expect_refused(put_alias(*c, std::string(300, 'a'), "v1"), 400, "invalid_name");
  auto alias = c->Get("/v1/aliases/live", bearer(kSearchKey));
  EXPECT_EQ(body_json(alias)["collection"], "v1");  // as it was
  EXPECT_EQ(body_json(c->Get("/v1/aliases", bearer(kSearchKey)))["aliases"].size(), 1u);
  // Repointed, the old collection can go.
  ASSERT_EQ(put_alias(*c, "live", "v2")->status, 200);
  EXPECT_EQ(c->Delete("/v1/collections/v1", bearer(kAdminKey))->status, 204);
}

TEST_F(AliasRoutes, EightClientsSearchingWhileTheAliasSwitchesSeeNoFailure) {
  auto daemon = start({"--threads", "12"});
  auto c = client(*daemon);
  two_versions(*c);
  ASSERT_EQ(put_alias(*c, "live", "v1")->status, 201);
  std::atomic<bool> stop{false};
  std::atomic<int> answered{0}, failed{0};
  std::vector<std::string> failures(8);
  std::vector<std::thread> searchers;
  for (int t = 0; t < 8; ++t)
    searchers.emplace_back([&, t] {
      auto mine = client(*daemon);
      while (!stop) {
        // Six search by a stored model, two by an upload (analysed while the alias moves).
        auto r = t < 6
                     ? mine->Get("/v1/collections/live/models/cat0/similar?k=5", bearer(kSearchKey))
                     : mine->Post("/v1/collections/live/search?format=off&k=5", bearer(kSearchKey),
                                  mesh("cat1"), "application/octet-stream");
        const json body = body_json(r);
        const bool whole =
            r && r->status == 200 && body.contains("collection") &&
            body["results"].size() == (body["collection"] == "v1" ? 1u : 2u) + (t < 6 ? 0u : 1u);
        if (!whole) {
          ++failed;
          failures[std::size_t(t)] = r ? std::to_string(r->status) + " " + r->body : "no response";
        }
        ++answered;
      }
    });
  int switches = 0;
  for (; switches < 60; ++switches) {
    auto r = put_alias(*c, "live", switches % 2 == 0 ? "v2" : "v1");
    ASSERT_TRUE(r && r->status == 200) << (r ? r->body : "no response");
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
  }
  stop = true;
  for (std::thread& t : searchers) t.join();
  std::string seen;
  for (const std::string& f : failures)
    if (!f.empty()) seen += f.substr(0, 300) + "\n";
  EXPECT_EQ(failed, 0) << seen;
  EXPECT_GT(answered, 100) << "the searches ran while the alias switched";
}

}  // namespace
}  // namespace reebdex::testing
