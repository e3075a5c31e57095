// The real daemon whose writes and syncs of its index fail (the fault library preloaded:
// tests/support/faulty_daemon.h): a full disk (ENOSPC on write) gives 507 "storage_full", an
// I/O error on write or sync 500 "storage_error", for a POST and for a DELETE alike; meanwhile
// /health and /ready stay 200, the failed change is not visible (a failed POST's model is absent,
// a failed DELETE's model still there), and once the fault clears the same daemon takes the
// same request (no restart). After a clean stop the file passes integrity_check and holds
// exactly the acknowledged models; restarted, the daemon serves and finds them all.
#include <gtest/gtest.h>

#include <set>

#include "support/faulty_daemon.h"
#include "support/index_audit.h"

namespace {

using nlohmann::json;
using reebdex::testing::body_json;
using reebdex::testing::error_code;
using reebdex::testing::FaultyDaemonFolder;
using reebdex::testing::tosca_mesh;

const std::string kModels = "/v1/collections/tosca/models";

struct Fault {
  std::string plan;  // a line for the fault library
  int status;
  std::string code;
  bool deletes_too;  // a DELETE reaches the failing call too (it writes a few pages only)
};

const std::vector<Fault> kFaults = {
    {"fail write 1 ENOSPC", 507, "storage_full", true},    // full from the first write on
    {"fail write 20 ENOSPC", 507, "storage_full", false},  // ... or filling up half-way
    {"fail write 1 EIO", 500, "storage_error", true},
    {"fail sync 1 EIO", 500, "storage_error", true},  // the commit's fsync
};

class DaemonIoFailures : public ::testing::Test {
 protected:
  httplib::Result post(httplib::Client& c, const std::string& name) {
    return c.Post(kModels + "?format=off&id=" + name, tosca_mesh(name), "application/octet-stream");
  }
  // The daemon answers, ready, and has exactly `ids`.
  void expect_serving(httplib::Client& c, const std::set<std::string>& ids,
                      const std::string& context) {
    for (const char* path : {"/health", "/ready"}) {
      auto r = c.Get(path);
      ASSERT_TRUE(r) << context;
      EXPECT_EQ(r->status, 200) << context << ": " << path << " " << r->body;
    }
    auto listed = c.Get(kModels + "?limit=1000");
    ASSERT_TRUE(listed) << context;
    std::set<std::string> got;
    const json page = body_json(listed);
    for (const json& m : page["results"]) got.insert(m["id"].get<std::string>());
    EXPECT_EQ(got, ids) << context;
    EXPECT_EQ(body_json(c.Get("/v1/collections/tosca"))["models"], ids.size()) << context;
  }
  void expect_failure(const httplib::Result& r, const Fault& fault, const std::string& context) {
    ASSERT_TRUE(r) << context << ": no answer";
    EXPECT_EQ(r->status, fault.status) << context << ": " << r->body;
    EXPECT_EQ(error_code(r), fault.code) << context;
  }

  FaultyDaemonFolder folder{"io-failures"};
};

// Four faults, each on a POST and (where a delete reaches the failing call) on a DELETE.
TEST_F(DaemonIoFailures, FailedWritesAreCleanErrorsAndTheDaemonRecoversWithoutRestart) {
  const std::vector<std::string> names = {"cat0", "dog0", "horse0", "david0"};  // one per fault
  std::set<std::string> stored;
  auto daemon = folder.start();
  auto c = FaultyDaemonFolder::client(*daemon);
  auto made = c->Post("/v1/collections", json{{"name", "tosca"}}.dump(), "application/json");
  ASSERT_TRUE(made);
  ASSERT_EQ(made->status, 201) << made->body;
  ASSERT_EQ(post(*c, "wolf0")->status, 201);
  stored.insert("wolf0");

  for (std::size_t i = 0; i < kFaults.size(); ++i) {
    const Fault& fault = kFaults[i];
    const std::string& name = names[i];
    const std::string context = "POST " + name + " with " + fault.plan;
    folder.arm(fault.plan);
    expect_failure(post(*c, name), fault, context);
    expect_serving(*c, stored, context);
    auto absent = c->Get(kModels + "/" + name);
    ASSERT_TRUE(absent);
    EXPECT_EQ(absent->status, 404) << context;
    folder.disarm();
    auto again = post(*c, name);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->status, 201) << context << ", then cleared: " << again->body;
    stored.insert(name);
    expect_serving(*c, stored, context + ", then cleared");
    if (!fault.deletes_too) continue;

    const std::string deletion = "DELETE " + name + " with " + fault.plan;
    folder.arm(fault.plan);
    expect_failure(c->Delete(kModels + "/" + name), fault, deletion);
    expect_serving(*c, stored, deletion);
    folder.disarm();
    ASSERT_EQ(c->Delete(kModels + "/" + name)->status, 204) << deletion << ", then cleared";
    stored.erase(name);
    ASSERT_EQ(post(*c, name)->status, 201) << deletion << ", then cleared";
    stored.insert(name);
  }
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();

  const auto audit = reebdex::testing::audit_index_file(folder.db(), folder.file("audit.db"));
  ASSERT_EQ(audit.error, "");
  EXPECT_EQ(audit.integrity, "ok");
  EXPECT_TRUE(audit.half_written.empty()) << audit.half_written.front();
  EXPECT_EQ(audit.models.at("tosca"), stored);

  daemon = folder.start();
  c = FaultyDaemonFolder::client(*daemon);
  expect_serving(*c, stored, "after a restart");
  auto found = c->Post("/v1/collections/tosca/search?k=1&format=off", tosca_mesh(names.back()),
                       "application/octet-stream");
  ASSERT_TRUE(found);
  EXPECT_EQ(body_json(found)["results"][0]["id"], names.back()) << found->body;
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
}

}  // namespace
