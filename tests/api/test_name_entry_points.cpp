// Every way a name enters the real daemon is held to storage's one rule (storage/name_validation.h:
// printable UTF-8, one URL path segment): a collection created, an alias put, a model put or
// posted, and the ids and labels of an import, which used to store "a/b", "." and ".." and, when
// replacing a model, a label with U+202E that a PUT refuses. Nothing refused is stored.
#include <gtest/gtest.h>

#include <thread>

#include "support/http_api_fixture.h"

namespace reebdex::testing {
namespace {

using nlohmann::json;

const std::string kRightToLeft = "\xE2\x80\xAE";  // U+202E

class NameEntryPoints : public HttpApi {
 protected:
  void SetUp() override {
    daemon_ = start();
    c_ = client(*daemon_);
    c_->set_url_encode(false);  // the targets below are encoded as they must reach the daemon
    create_collection(*c_, "c");
  }
  void expect_refused(const httplib::Result& r, int status, const std::string& code) {
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, status) << r->body;
    EXPECT_EQ(error_code(r), code) << r->body;
  }
  // The report of an import of `meshes` with these "ids" and "labels" lines, once it has ended.
  json imported(const std::vector<std::string>& meshes, const std::string& ids,
                const std::string& labels) {
    httplib::MultipartFormDataItems items;
    for (const std::string& m : meshes) items.push_back({"mesh", mesh(m), m + ".off", "model/off"});
    items.push_back({"ids", ids, "", ""});
    items.push_back({"labels", labels, "", ""});
    auto r = c_->Post("/v1/collections/c/import", bearer(kAdminKey), items);
    EXPECT_TRUE(r && r->status == 202) << (r ? r->body : "no answer");
    const std::string location = r ? r->get_header_value("Location") : "";
    json report;
    for (int i = 0; i < 1200; ++i) {
      report = body_json(c_->Get(location, bearer(kSearchKey)));
      if (report.value("state", "") != "running") break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return report;
  }
  std::int64_t models() {
    return body_json(c_->Get("/v1/collections/c", bearer(kSearchKey))).value("models", -1);
  }

  std::unique_ptr<Daemon> daemon_;
  std::unique_ptr<httplib::Client> c_;
};

TEST_F(NameEntryPoints, ImportedIdsThatAreNoPathSegmentAreRefusedEachWithItsCode) {
  const json report = imported({"cat0", "dog0", "horse0"}, "a/b\n.\n..\n", "\n\n\n");
  EXPECT_EQ(report["state"], "done") << report;
  EXPECT_EQ(report["done"], 0) << report;
  ASSERT_EQ(report["failed"], 3) << report;
  for (const json& f : report["failures"]) EXPECT_EQ(f["code"], "invalid_name") << f;
  EXPECT_EQ(models(), 0);
}

TEST_F(NameEntryPoints, AnImportReplacingAModelIsHeldToTheLabelRuleOfAPut) {
  add(*c_, "c", "cat0", "cat");
  // The PUT's refusal, and the import's, for the same label.
  expect_refused(c_->Put("/v1/collections/c/models/cat0?format=off&label=gpj%E2%80%AEexe",
                         bearer(kAdminKey), mesh("cat0"), "application/octet-stream"),
                 400, "invalid_name");
  const json report = imported({"cat0"}, "cat0\n", "gpj" + kRightToLeft + "exe\n");
  ASSERT_EQ(report["failed"], 1) << report;
  EXPECT_EQ(report["failures"][0]["code"], "invalid_name") << report;
  EXPECT_EQ(body_json(c_->Get("/v1/collections/c/models/cat0", bearer(kSearchKey)))["label"],
            "cat");
  // A label that keeps the stored one, or a new printable one, is taken.
  EXPECT_EQ(imported({"cat0"}, "cat0\n", "cat/kitten\n")["done"], 1);
  EXPECT_EQ(body_json(c_->Get("/v1/collections/c/models/cat0", bearer(kSearchKey)))["label"],
            "cat/kitten");
}

TEST_F(NameEntryPoints, AliasesCollectionsAndModelsAreOnePathSegment) {
  const std::string to_c = json{{"collection", "c"}}.dump();
  for (const char* encoded : {"%2E%2E", "%2E", ".%2E", "%E2%80%AE"})
    expect_refused(
        c_->Put(std::string("/v1/aliases/") + encoded, bearer(kAdminKey), to_c, "application/json"),
        400, "invalid_name");
  expect_refused(c_->Put("/v1/aliases/a%2Fb", bearer(kAdminKey), to_c, "application/json"), 400,
                 "invalid_path");
  EXPECT_TRUE(body_json(c_->Get("/v1/aliases", bearer(kSearchKey)))["aliases"].empty());
  for (const char* name : {"a/b", ".", "..", "/"})
    expect_refused(c_->Post("/v1/collections", bearer(kAdminKey), json{{"name", name}}.dump(),
                            "application/json"),
                   400, "invalid_name");
  EXPECT_EQ(body_json(c_->Get("/v1/collections", bearer(kSearchKey)))["collections"].size(), 1u);
  for (const char* id : {"..", ".", "a%2Fb"})
    expect_refused(c_->Post(std::string("/v1/collections/c/models?format=off&id=") + id,
                            bearer(kAdminKey), mesh("cat0"), "application/octet-stream"),
                   400, "invalid_id");
  expect_refused(c_->Put("/v1/collections/c/models/%2E%2E?format=off", bearer(kAdminKey),
                         mesh("cat0"), "application/octet-stream"),
                 400, "invalid_id");
  // A file name whose stem is no id ("..off" is "." and an extension) is named by its bytes.
  httplib::MultipartFormDataItems items = {{"mesh", mesh("dog0"), "..off", "model/off"}};
  auto posted = c_->Post("/v1/collections/c/models", bearer(kAdminKey), items);
  ASSERT_TRUE(posted);
  EXPECT_EQ(posted->status, 201) << posted->body;
  EXPECT_EQ(body_json(posted)["id"].get<std::string>().size(), 16u) << posted->body;
  EXPECT_EQ(models(), 1);
}

}  // namespace
}  // namespace reebdex::testing
