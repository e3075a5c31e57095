// One answer, one shape, against the real daemon: a write's answer and a later GET of the model
// agree field for field and bit for bit; signatures come only when asked for; an upload without
// an id whose bytes are stored already answers with that model instead of adding a duplicate; a
// mesh route without a body says the mesh is missing; one error code has one wording on every
// route; and the contract the daemon serves is api/openapi.yaml, its JSON the same document.
#include <gtest/gtest.h>
#include <httplib.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "api/route_table.h"
#include "support/http_api_fixture.h"
#include "support/raw_http.h"

namespace {

using namespace reebdex::testing;
using nlohmann::json;

class ModelAnswers : public HttpApi {};

TEST_F(ModelAnswers, AWriteAndALaterGetAgreeFieldForField) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "m");
  for (const std::string signatures : {"", "&signatures=1"}) {
    SCOPED_TRACE(signatures);
    auto put = c->Put("/v1/collections/m/models/cat0?format=off" + signatures, bearer(kAdminKey),
                      mesh("cat0"), "application/octet-stream");
    ASSERT_TRUE(put);
    ASSERT_TRUE(put->status == 201 || put->status == 200) << put->body;
    auto get =
        c->Get("/v1/collections/m/models/cat0?" + signatures.substr(signatures.empty() ? 0 : 1),
               bearer(kSearchKey));
    ASSERT_TRUE(get);
    ASSERT_EQ(get->status, 200) << get->body;
    const json written = body_json(put), read = body_json(get);
    // Every field of the GET is in the write's answer with the same value (as JSON numbers
    // printed in full: a difference in the last bit would show).
    for (const auto& [key, value] : read.items())
      EXPECT_EQ(written.at(key).dump(), value.dump()) << key;
    // And the write adds only what the write alone knows.
    std::set<std::string> extra;
    for (const auto& [key, value] : written.items())
      if (!read.contains(key)) extra.insert(key);
    EXPECT_EQ(extra, (std::set<std::string>{"format", "repairs", "timings_ms"}));
    ASSERT_FALSE(read["charts"].empty());
    for (const char* field : {"arc", "boundary_perimeters", "face_count", "area_ratio"})
      EXPECT_TRUE(read["charts"][0].contains(field)) << field;
    EXPECT_EQ(read["charts"][0].contains("signature"), !signatures.empty());
    if (!signatures.empty()) {
      EXPECT_EQ(read["charts"][0]["signature"].size(), 64u);
    }
  }
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

TEST_F(ModelAnswers, AnUploadWithoutAnIdOfBytesStoredAnswersWithTheStoredModel) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "m");
  add(*c, "m", "cat0", "cat");
  // The same bytes under another file name, no id: the stored model, nothing added.
  auto again = c->Post("/v1/collections/m/models?format=off&filename=kitty.off", bearer(kAdminKey),
                       mesh("cat0"), "application/octet-stream");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200) << again->body;
  EXPECT_EQ(body_json(again)["id"], "cat0");
  EXPECT_EQ(body_json(again)["existing"], true);
  EXPECT_EQ(again->get_header_value("Location"), "/v1/collections/m/models/cat0");
  // Asked for by id, the same bytes are a model of that id.
  auto named = c->Post("/v1/collections/m/models?format=off&id=twin", bearer(kAdminKey),
                       mesh("cat0"), "application/octet-stream");
  ASSERT_TRUE(named);
  EXPECT_EQ(named->status, 201) << named->body;
  EXPECT_FALSE(body_json(named).contains("existing"));
  // Other bytes without an id are a new model.
  auto other = c->Post("/v1/collections/m/models?format=off&filename=dog0.off", bearer(kAdminKey),
                       mesh("dog0"), "application/octet-stream");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 201) << other->body;
  // Asking for another label (or payload) than the stored model's is refused, not dropped.
  auto relabelled = c->Post("/v1/collections/m/models?format=off&filename=kitty.off&label=feline",
                            bearer(kAdminKey), mesh("cat0"), "application/octet-stream");
  ASSERT_TRUE(relabelled);
  EXPECT_EQ(relabelled->status, 409);
  EXPECT_EQ(error_code(relabelled), "model_exists");
  EXPECT_NE(relabelled->body.find("cat0"), std::string::npos) << relabelled->body;
  // Found in review: six uploads of one file at once added six models; the check inside the
  // write's transaction makes it one.
  const std::string horse = mesh("horse0");
  std::vector<std::thread> uploads;
  std::vector<int> statuses(6, 0);
  for (int i = 0; i < 6; ++i)
    uploads.emplace_back([&, i] {
      auto own = client(*daemon);
      auto r = own->Post(
          "/v1/collections/m/models?format=off&filename=race" + std::to_string(i) + ".off",
          bearer(kAdminKey), horse, "application/octet-stream");
      statuses[std::size_t(i)] = r ? r->status : -1;
    });
  for (std::thread& t : uploads) t.join();
  EXPECT_EQ(std::count(statuses.begin(), statuses.end(), 201), 1);
  EXPECT_EQ(std::count(statuses.begin(), statuses.end(), 200), 5);
  auto list = c->Get("/v1/collections/m/models", bearer(kSearchKey));
  ASSERT_TRUE(list);
  EXPECT_EQ(body_json(list)["total"], 4);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

TEST_F(ModelAnswers, ASearchWithoutABodySaysTheMeshIsMissing) {
  auto daemon = start();
  create_collection(*client(*daemon), "m");
  const RawResponse r = raw_exchange(daemon->port(),
                                     "POST /v1/collections/m/search HTTP/1.1\r\nHost: 127.0.0.1\r\n"
                                     "Authorization: Bearer " +
                                         kSearchKey + "\r\n\r\n");
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(json::parse(r.body, nullptr, false)["error"]["code"], "mesh_missing") << r.body;
  // Without the key, the key is what is missing (found in review: the body was said first).
  const RawResponse no_key = raw_exchange(
      daemon->port(), "POST /v1/collections/m/search HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  EXPECT_EQ(no_key.status, 401);
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

TEST_F(ModelAnswers, OneCodeHasOneWordingOnEveryRoute) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "m");
  std::set<std::string> model_messages, collection_messages;
  const auto note = [](const httplib::Result& r, const std::string& code,
                       std::set<std::string>& messages) {
    ASSERT_TRUE(r);
    EXPECT_EQ(error_code(r), code) << r->body;
    messages.insert(body_json(r)["error"]["message"]);
  };
  const std::string model = "/v1/collections/m/models/nope";
  const auto model_missing = [&](const httplib::Result& r) {
    note(r, "model_not_found", model_messages);
  };
  model_missing(c->Get(model, bearer(kSearchKey)));
  model_missing(c->Delete(model, bearer(kAdminKey)));
  model_missing(c->Get(model + "/similar", bearer(kSearchKey)));
  model_missing(c->Get(model + "/mesh", bearer(kSearchKey)));
  model_missing(c->Get(model + "/thumbnail.png", bearer(kSearchKey)));
  model_missing(c->Patch(model, bearer(kAdminKey), R"({"payload":{}})", "application/json"));
  const std::string collection = "/v1/collections/nope";
  const auto collection_missing = [&](const httplib::Result& r) {
    note(r, "collection_not_found", collection_messages);
  };
  collection_missing(c->Get(collection, bearer(kSearchKey)));
  collection_missing(c->Delete(collection, bearer(kAdminKey)));
  collection_missing(c->Get(collection + "/models", bearer(kSearchKey)));
  collection_missing(c->Get(collection + "/models/x/similar", bearer(kSearchKey)));
  collection_missing(c->Post(collection + "/search?format=off", bearer(kSearchKey), mesh("cat0"),
                             "application/octet-stream"));
  collection_missing(c->Put(collection + "/models/x?format=off", bearer(kAdminKey), mesh("cat0"),
                            "application/octet-stream"));
  EXPECT_EQ(model_messages, (std::set<std::string>{"collection m has no model nope"}));
  EXPECT_EQ(collection_messages, (std::set<std::string>{"no collection named nope"}));
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

TEST_F(ModelAnswers, TheServedContractIsTheFileAndItsJsonTheSameDocument) {
  auto daemon = start();
  auto c = client(*daemon);
  std::ifstream file(std::string(REEBDEX_SOURCE_DIR) + "/api/openapi.yaml");
  std::stringstream text;
  text << file.rdbuf();
  auto yaml = c->Get("/v1/openapi.yaml");  // no key: the contract is public
  ASSERT_TRUE(yaml);
  ASSERT_EQ(yaml->status, 200);
  EXPECT_EQ(yaml->body, text.str());
  auto as_json = c->Get("/v1/openapi.json");
  ASSERT_TRUE(as_json);
  ASSERT_EQ(as_json->status, 200);
  EXPECT_EQ(as_json->get_header_value("Content-Type"), "application/json");
  const json contract = body_json(as_json);
  // Every route of the table is in the JSON, with its method.
  for (const reebdex::RouteSpec& route : reebdex::route_table()) {
    std::string method(route.method);
    for (char& ch : method) ch = char(std::tolower(ch));
    EXPECT_TRUE(contract["paths"].contains(std::string(route.path)) &&
                contract["paths"][std::string(route.path)].contains(method))
        << route.method << " " << route.path;
  }
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

}  // namespace
