// The fixture of the end-to-end API tests (api/test_http_api, api/test_http_keys,
// api/test_http_operations): the real `reebdex serve` on a fresh folder's index with an admin and
// a search key (given by file), a client for it, and TOSCA animals to index.
#pragma once

#include <gtest/gtest.h>
#include <httplib.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "support/daemon_process.h"
#include "support/http_testing.h"

namespace reebdex::testing {

class HttpApi : public ::testing::Test {
 protected:
  static inline const std::string kAdminKey = "admin-key-for-tests-0123456789";
  static inline const std::string kSearchKey = "search-key-for-tests-9876543210";

  // A TOSCA mesh's bytes (OFF).
  static std::string mesh(const std::string& name) { return tosca_mesh(name); }

  // Starts the daemon on dir's database with both keys (by file) and `extra` arguments (4
  // connection threads unless they say).
  std::unique_ptr<Daemon> start(std::vector<std::string> extra = {}, bool keys = true) {
    std::vector<std::string> args = {"--db", db(), "--listen", "127.0.0.1:0"};
    if (std::find(extra.begin(), extra.end(), "--threads") == extra.end())
      args.insert(args.end(), {"--threads", "4"});
    if (keys) {
      std::ofstream(dir.file("admin.key")) << kAdminKey << "\n";
      std::ofstream(dir.file("search.key")) << kSearchKey << "\n";
      args.insert(args.end(), {"--admin-key-file", dir.file("admin.key"), "--search-key-file",
                               dir.file("search.key")});
    }
    args.insert(args.end(), extra.begin(), extra.end());
    auto daemon = std::make_unique<Daemon>(args, dir.file("daemon.log"));
    EXPECT_GT(daemon->port(), 0) << daemon->log();
    return daemon;
  }

  std::unique_ptr<httplib::Client> client(const Daemon& d) {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", d.port());
    c->set_read_timeout(120, 0);
    c->set_write_timeout(120, 0);
    return c;
  }

  std::string db() const { return dir.file("index.sqlite3"); }

  void create_collection(httplib::Client& c, const std::string& name) {
    auto r = c.Post("/v1/collections", bearer(kAdminKey), nlohmann::json{{"name", name}}.dump(),
                    "application/json");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 201) << r->body;
  }

  void add(httplib::Client& c, const std::string& collection, const std::string& name,
           const std::string& label) {
    auto r = c.Post(
        "/v1/collections/" + collection + "/models?format=off&id=" + name + "&label=" + label,
        bearer(kAdminKey), mesh(name), "application/octet-stream");
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 201) << r->body;
  }

  // Two or three poses of four animals; the held-back poses are the queries.
  void index_animals(httplib::Client& c) {
    create_collection(c, "tosca");
    for (const auto& [name, label] :
         std::vector<std::pair<std::string, std::string>>{{"cat0", "cat"},
                                                          {"cat1", "cat"},
                                                          {"cat4", "cat"},
                                                          {"horse0", "horse"},
                                                          {"horse5", "horse"},
                                                          {"horse7", "horse"},
                                                          {"centaur0", "centaur"},
                                                          {"centaur1", "centaur"},
                                                          {"dog0", "dog"},
                                                          {"dog1", "dog"},
                                                          {"david0", "david"},
                                                          {"david1", "david"}})
      add(c, "tosca", name, label);
  }

  TempDir dir{"reebdex-http"};
};

}  // namespace reebdex::testing
