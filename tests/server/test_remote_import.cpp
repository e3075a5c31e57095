// `reebdex index --url` (server/remote_import.h) into the real daemon: a folder of meshes with
// labels is imported, in several batches, with its failures summarised and exit 1; a wrong key,
// a daemon that is not there and --db with --url are refused with what went wrong. Task ids are
// never those of a daemon started before (a client following an old task's URL must not read
// another import), and the command refuses to follow a report of another task than its own.
#include <gtest/gtest.h>
#include <httplib.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "support/command_run.h"
#include "support/http_testing.h"

namespace reebdex::testing {
namespace {

namespace fs = std::filesystem;

class RemoteImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir.path() / "meshes" / "sub");
    std::ofstream labels(dir.file("labels.csv"));
    labels << "file,class\n";
    for (const char* name : {"cat0", "cat1", "horse0", "horse5", "wolf0"}) {
      const std::string file = std::string(name) + ".off";
      fs::copy_file(std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/" + file,
                    dir.path() / "meshes" / (name[0] == 'h' ? "sub/" + file : file));
      labels << file << ',' << std::string(name).substr(0, std::string(name).size() - 1) << '\n';
    }
    std::ofstream(dir.file("meshes/broken.off")) << "OFF\n3 1 0\n0 0 0\n";
    std::ofstream(dir.file("admin.key")) << kKey << "\n";
    std::ofstream(dir.file("wrong.key")) << "not-the-key-at-all-0123456789\n";
    daemon = std::make_unique<Daemon>(
        std::vector<std::string>{"--db", dir.file("index.db"), "--listen", "127.0.0.1:0",
                                 "--admin-key-file", dir.file("admin.key")},
        dir.file("daemon.log"));
    ASSERT_GT(daemon->port(), 0) << daemon->log();
    url = "http://127.0.0.1:" + std::to_string(daemon->port());
  }
  nlohmann::json get(const std::string& path) {
    httplib::Client c("127.0.0.1", daemon->port());
    return body_json(c.Get(path, bearer(kKey)));
  }

  static inline const std::string kKey = "remote-import-admin-key-0123456789";
  TempDir dir{"reebdex-remote"};
  std::unique_ptr<Daemon> daemon;
  std::string url;
};

TEST_F(RemoteImportTest, AFolderIsImportedIntoTheRunningDaemon) {
  const CommandRun run = run_reebdex_with_stderr(
      "index --url " + url + " --key-file " + dir.file("admin.key") + " --collection tosca " +
      "--labels " + dir.file("labels.csv") + " " + dir.file("meshes"));
  EXPECT_EQ(run.exit_code, 1) << run.err;  // broken.off failed
  EXPECT_NE(run.err.find("6 files: 5 indexed"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("mesh_truncated: 1"), std::string::npos) << run.err;
  EXPECT_EQ(get("/v1/collections/tosca")["models"], 5);
  // Ids as `index --db` gives them, the path under the folder; labels from the CSV.
  std::map<std::string, std::string> labels;
  const nlohmann::json listed = get("/v1/collections/tosca/models");
  for (const auto& m : listed["results"]) labels[m["id"]] = m["label"];
  EXPECT_EQ(labels, (std::map<std::string, std::string>{{"cat0.off", "cat"},
                                                        {"cat1.off", "cat"},
                                                        {"sub:horse0.off", "horse"},
                                                        {"sub:horse5.off", "horse"},
                                                        {"wolf0.off", "wolf"}}))
      << listed;
  // The daemon followed the imports as tasks.
  EXPECT_GE(get("/v1/tasks")["tasks"].size(), 1u);
}

TEST_F(RemoteImportTest, RefusalsSayWhatWentWrong) {
  CommandRun run =
      run_reebdex_with_stderr("index --url " + url + " --key-file " + dir.file("wrong.key") +
                              " --collection c " + dir.file("meshes"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("403 forbidden"), std::string::npos) << run.err;
  run = run_reebdex_with_stderr("index --url http://127.0.0.1:1 --collection c " +
                                dir.file("meshes"));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("cannot create collection c"), std::string::npos) << run.err;
  run = run_reebdex_with_stderr("index --url " + url + " --db x.db --collection c " +
                                dir.file("meshes"));
  EXPECT_NE(run.exit_code, 0);
  run = run_reebdex_with_stderr("index --url " + url + " --collection c --persistence 0.2 " +
                                dir.file("meshes"));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("keeps its own settings"), std::string::npos) << run.err;
  EXPECT_TRUE(get("/v1/collections")["collections"].empty());
}

// A daemon that takes smaller bodies than a batch: each refused batch's files are failures with
// the daemon's code, and the run goes on to the end instead of stopping at the first.
TEST_F(RemoteImportTest, BatchesTooLargeForTheDaemonAreFailuresAndTheRestGoOn) {
  daemon.reset();
  daemon =
      std::make_unique<Daemon>(std::vector<std::string>{"--db", dir.file("small.db"), "--listen",
                                                        "127.0.0.1:0", "--max-body", "200k"},
                               dir.file("small.log"));
  ASSERT_GT(daemon->port(), 0) << daemon->log();
  const CommandRun run =
      run_reebdex_with_stderr("index --url http://127.0.0.1:" + std::to_string(daemon->port()) +
                              " --collection c " + dir.file("meshes"));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("6 files: 0 indexed"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("body_too_large: 6"), std::string::npos) << run.err;
}

// One mesh imported over HTTP into `collection`; the task's id once it has ended.
std::string import_one(int port, const std::string& key, const std::string& collection) {
  httplib::Client c("127.0.0.1", port);
  EXPECT_EQ(c.Post("/v1/collections", bearer(key), "{\"name\": \"" + collection + "\"}",
                   "application/json")
                ->status,
            201);
  const httplib::MultipartFormDataItems items = {
      {"mesh", tosca_mesh("cat0"), "cat0.off", "application/octet-stream"}};
  auto r = c.Post("/v1/collections/" + collection + "/import", bearer(key), items);
  EXPECT_TRUE(r && r->status == 202) << (r ? r->body : "no answer");
  const std::string id = body_json(r).value("id", "");
  for (int i = 0; i < 600 && body_json(c.Get("/v1/tasks/" + id, bearer(key)))["state"] == "running";
       ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return id;
}

TEST_F(RemoteImportTest, TaskIdsOfADaemonKilledAndStartedAgainAreNeverReused) {
  const std::string first = import_one(daemon->port(), kKey, "before");
  ASSERT_FALSE(first.empty());
  daemon.reset();  // kill -9
  daemon = std::make_unique<Daemon>(
      std::vector<std::string>{"--db", dir.file("index.db"), "--listen", "127.0.0.1:0",
                               "--admin-key-file", dir.file("admin.key")},
      dir.file("daemon.log"));
  ASSERT_GT(daemon->port(), 0) << daemon->log();
  const std::string second = import_one(daemon->port(), kKey, "after");
  EXPECT_NE(second, first);
  httplib::Client c("127.0.0.1", daemon->port());
  // The old URL names no task now, rather than the new import of another collection.
  EXPECT_EQ(error_code(c.Get("/v1/tasks/" + first, bearer(kKey))), "task_not_found");
  EXPECT_EQ(body_json(c.Get("/v1/tasks/" + second, bearer(kKey)))["collection"], "after");
  EXPECT_EQ(get("/v1/collections/before")["models"], 1);
}

// A server that answers the import with one task and its progress with another's (as a daemon
// reusing ids would): the command stops, says so, and counts nothing of it as indexed. The real
// daemon no longer reuses ids (above), so a stand-in plays that daemon here.
TEST_F(RemoteImportTest, AReportOfAnotherTaskIsNotTakenForTheImports) {
  httplib::Server stale;
  stale.Post("/v1/collections", [](const httplib::Request&, httplib::Response& res) {
    res.status = 201;
    res.set_content("{\"name\": \"c\"}", "application/json");
  });
  const std::string started = R"({"id": "import-1", "collection": "c", "state": "running",
                                  "total": 6, "done": 0, "failed": 0, "failures": []})";
  stale.Post("/v1/collections/c/import", [&](const httplib::Request&, httplib::Response& res) {
    res.status = 202;
    res.set_header("Location", "/v1/tasks/import-1");
    res.set_content(started, "application/json");
  });
  stale.Get("/v1/tasks/import-1", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(R"({"id": "import-1", "collection": "other", "state": "done", "total": 6,
                        "done": 6, "failed": 0, "failures": []})",
                    "application/json");
  });
  const int port = stale.bind_to_any_port("127.0.0.1");
  std::thread serving([&] { stale.listen_after_bind(); });
  const CommandRun run =
      run_reebdex_with_stderr("index --url http://127.0.0.1:" + std::to_string(port) +
                              " --collection c " + dir.file("meshes"));
  stale.stop();
  serving.join();
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("answers for another task"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("\"other\""), std::string::npos) << run.err;
}

}  // namespace
}  // namespace reebdex::testing
