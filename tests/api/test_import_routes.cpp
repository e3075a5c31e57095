// Bulk imports over HTTP (api/routes/import_routes.cpp, catalog/import_tasks.h) on the real
// daemon: many meshes in one multipart request, answered 202 with a task whose report counts
// what was stored and names each failure with its code; ids and labels from fields or file
// names; cancelling stops taking meshes; every refusal has its code; and a model the task
// reported done survives kill -9.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <map>
#include <thread>

#include "support/http_api_fixture.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

class ImportRoutes : public HttpApi {
 protected:
  static httplib::MultipartFormData part(const std::string& name) {
    return {"mesh", mesh(name), name + ".off", "model/off"};
  }
  httplib::Result import(httplib::Client& c, const httplib::MultipartFormDataItems& items,
                         const std::string& collection = "c", const std::string& key = kAdminKey) {
    return c.Post("/v1/collections/" + collection + "/import", bearer(key), items);
  }
  // The task's report once it has stored `done` models (or after 12 s).
  json midway(httplib::Client& c, const std::string& location, int done) {
    json report;
    for (int i = 0; i < 1200; ++i) {
      report = body_json(c.Get(location, bearer(kSearchKey)));
      if (report["done"] >= done) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return report;
  }
  // The task's report once it has ended (or after a minute).
  json ended(httplib::Client& c, const std::string& location) {
    json report;
    for (int i = 0; i < 1200; ++i) {
      report = body_json(c.Get(location, bearer(kSearchKey)));
      if (report.value("state", "") != "running") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return report;
  }
};

TEST_F(ImportRoutes, ManyMeshesInOneRequestAreStoredByATask) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "c");
  httplib::MultipartFormDataItems items = {part("cat0"), part("dog0"), part("horse0")};
  items.push_back({"mesh", "not a mesh at all", "notes.txt", "text/plain"});
  items.push_back({"mesh", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "cut.off", "model/off"});
  items.push_back({"labels", "cat\ndog\nhorse\nnotes\ncut\n", "", ""});
  auto r = import(*c, items);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const std::string location = r->get_header_value("Location");
  EXPECT_EQ(location.rfind("/v1/tasks/", 0), 0u) << location;
  EXPECT_EQ(body_json(r)["total"], 5);
  const json report = ended(*c, location);
  EXPECT_EQ(report["state"], "done") << report;
  EXPECT_EQ(report["done"], 3);
  EXPECT_EQ(report["failed"], 2);
  std::map<std::string, std::string> codes;
  for (const json& f : report["failures"]) codes[f["id"]] = f["code"];
  EXPECT_EQ(codes, (std::map<std::string, std::string>{{"notes", "mesh_format_unknown"},
                                                       {"cut", "mesh_truncated"}}))
      << report;
  EXPECT_GT(report["models_per_second"].get<double>(), 0);
  EXPECT_TRUE(report["eta_seconds"].is_null());  // ended
  EXPECT_EQ(body_json(c->Get("/v1/collections/c/models/dog0", bearer(kSearchKey)))["label"], "dog");
  EXPECT_EQ(body_json(c->Get("/v1/collections/c", bearer(kSearchKey)))["models"], 3);
  auto list = body_json(c->Get("/v1/tasks", bearer(kSearchKey)));
  ASSERT_EQ(list["tasks"].size(), 1u);
  EXPECT_EQ(list["tasks"][0]["id"], report["id"]);

  // Ids from a field; an id already there is replaced.
  auto again = import(*c, {part("cat1"), part("wolf0"), {"ids", "dog0\nwolf\n", "", ""}});
  ASSERT_TRUE(again && again->status == 202) << (again ? again->body : "no response");
  EXPECT_EQ(ended(*c, again->get_header_value("Location"))["done"], 2);
  EXPECT_EQ(body_json(c->Get("/v1/collections/c", bearer(kSearchKey)))["models"], 4);
  EXPECT_EQ(body_json(c->Get("/v1/collections/c/models/dog0", bearer(kSearchKey)))["label"], "");
}

TEST_F(ImportRoutes, RefusalsHaveTheirCodesAndStoreNothing) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "c");
  const auto expect_refused = [](const httplib::Result& r, int status, const std::string& code) {
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, status) << r->body;
    EXPECT_EQ(error_code(r), code);
  };
  expect_refused(import(*c, {part("cat0")}, "absent"), 404, "collection_not_found");
  expect_refused(import(*c, {part("cat0")}, "c", kSearchKey), 403, "forbidden");
  expect_refused(import(*c, {{"labels", "x\n", "", ""}}), 400, "mesh_missing");
  expect_refused(import(*c, {part("cat0"), {"labels", "a\nb\n", "", ""}}), 400,
                 "invalid_parameter");
  expect_refused(import(*c, {part("cat0"), part("cat0")}), 400, "invalid_id");
  expect_refused(c->Post("/v1/collections/c/import", bearer(kAdminKey), mesh("cat0"), "model/off"),
                 415, "unsupported_media_type");
  expect_refused(c->Get("/v1/tasks/import-99", bearer(kSearchKey)), 404, "task_not_found");
  expect_refused(c->Delete("/v1/tasks/import-99", bearer(kAdminKey)), 404, "task_not_found");
  EXPECT_EQ(body_json(c->Get("/v1/collections/c", bearer(kSearchKey)))["models"], 0);
  EXPECT_TRUE(body_json(c->Get("/v1/tasks", bearer(kSearchKey)))["tasks"].empty());
}

// Thirty copies of TOSCA meshes under other ids: long enough to be cancelled, or killed, midway.
httplib::MultipartFormDataItems many_meshes(int n) {
  const char* names[] = {"cat0", "dog0", "horse0", "wolf0", "centaur0", "david0"};
  httplib::MultipartFormDataItems items;
  std::string ids;
  for (int i = 0; i < n; ++i) {
    items.push_back(
        {"mesh", tosca_mesh(names[i % 6]), std::string(names[i % 6]) + ".off", "model/off"});
    ids += "m" + std::to_string(i) + "\n";
  }
  items.push_back({"ids", ids, "", ""});
  return items;
}

TEST_F(ImportRoutes, ACancelledImportStopsTakingMeshes) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "c");
  auto r = import(*c, many_meshes(30));
  ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no response");
  const std::string location = r->get_header_value("Location");
  midway(*c, location, 2);
  auto cancelled = c->Delete(location, bearer(kAdminKey));
  ASSERT_TRUE(cancelled && cancelled->status == 200) << (cancelled ? cancelled->body : "");
  const json report = body_json(cancelled);
  EXPECT_EQ(report["state"], "cancelled") << report;
  EXPECT_LT(report["done"].get<int>(), 30);
  // What it says is stored is what is stored.
  EXPECT_EQ(body_json(c->Get("/v1/collections/c", bearer(kSearchKey)))["models"], report["done"]);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(body_json(c->Get(location, bearer(kSearchKey)))["done"], report["done"]);
}

TEST_F(ImportRoutes, AtMostFourRunAtOnceAndAnAliasIsResolvedOnce) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "c");
  create_collection(*c, "other");
  auto alias =
      c->Put("/v1/aliases/live", bearer(kAdminKey), R"({"collection": "c"})", "application/json");
  ASSERT_TRUE(alias && alias->status == 201);
  std::vector<std::string> running;
  for (int i = 0; i < 4; ++i) {
    auto r = import(*c, many_meshes(30), "live");
    ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no response");
    EXPECT_EQ(body_json(r)["collection"], "c");  // the alias's collection, from the start
    running.push_back(r->get_header_value("Location"));
  }
  auto fifth = import(*c, many_meshes(2));
  ASSERT_TRUE(fifth);
  EXPECT_EQ(fifth->status, 503) << fifth->body;
  EXPECT_EQ(error_code(fifth), "imports_busy");
  // Repointed midway, the imports still go to the collection they began with.
  ASSERT_EQ(c->Put("/v1/aliases/live", bearer(kAdminKey), R"({"collection": "other"})",
                   "application/json")
                ->status,
            200);
  int most_done = 0;  // by one import; the four store the same 30 ids
  for (const std::string& location : running) {
    auto cancelled = c->Delete(location, bearer(kAdminKey));
    ASSERT_TRUE(cancelled && cancelled->status == 200);
    most_done = std::max(most_done, body_json(cancelled)["done"].get<int>());
  }
  EXPECT_EQ(body_json(c->Get("/v1/collections/other", bearer(kSearchKey)))["models"], 0);
  const int stored = body_json(c->Get("/v1/collections/c", bearer(kSearchKey)))["models"];
  EXPECT_GE(stored, most_done);
  EXPECT_LE(stored, 30);
  EXPECT_EQ(import(*c, many_meshes(2))->status, 202);  // room again
}

TEST_F(ImportRoutes, EveryModelReportedDoneSurvivesKillNine) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "c");
  auto r = import(*c, many_meshes(30));
  ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no response");
  const json report = midway(*c, r->get_header_value("Location"), 5);
  const int acknowledged = report["done"];
  ASSERT_GE(acknowledged, 5);
  ::kill(daemon->pid(), SIGKILL);
  daemon->wait_exit(std::chrono::seconds(10));
  daemon = start();
  c = client(*daemon);
  const int stored = body_json(c->Get("/v1/collections/c", bearer(kSearchKey)))["models"];
  EXPECT_GE(stored, acknowledged);
  EXPECT_LE(stored, 30);
  // Which ones: a worker takes meshes in order, so the first `acknowledged` minus those in flight
  // are certainly there; every model there is whole (it loads, or the daemon would say damaged).
  EXPECT_EQ(body_json(c->Get("/v1/collections/c", bearer(kSearchKey)))["damaged_models"], 0);
  EXPECT_TRUE(body_json(c->Get("/v1/tasks", bearer(kSearchKey)))["tasks"].empty());
}

}  // namespace
}  // namespace reebdex::testing
