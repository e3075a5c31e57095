// What the daemon tests share: a temporary folder per test, file bytes, bearer headers and the
// JSON error code of a response.
#pragma once

#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/daemon_process.h"

namespace reebdex::testing {

inline std::string read_file(const std::string& path) {
  return daemon_read_file(path);
}

// A TOSCA mesh's bytes (OFF), from ../shared.
inline std::string tosca_mesh(const std::string& name) {
  const std::string path =
      std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/" + name + ".off";
  const std::string bytes = read_file(path);
  EXPECT_FALSE(bytes.empty()) << "missing " << path;
  return bytes;
}

// The value of one sample line of the daemon's /metrics ("NAME{LABELS} VALUE"), or -1 if absent.
inline double metric(int port, const std::string& sample) {
  httplib::Client client("127.0.0.1", port);
  auto r = client.Get("/metrics");
  if (!r) return -1;
  const std::size_t at = r->body.find("\n" + sample + " ");
  if (at == std::string::npos) return -1;
  return std::stod(r->body.substr(at + sample.size() + 2));
}

// A fresh folder per test, named after it, removed at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "reebdex") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(::testing::TempDir()) /
            (prefix + "-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline httplib::Headers bearer(const std::string& key) {
  return {{"Authorization", "Bearer " + key}};
}

inline nlohmann::json body_json(const httplib::Result& r) {
  if (!r) return nlohmann::json();
  return nlohmann::json::parse(r->body, nullptr, false);
}

// The stable code of a JSON error response (which always has a message too), or a description
// of what came instead.
inline std::string error_code(const httplib::Result& r) {
  const nlohmann::json j = body_json(r);
  if (!j.is_object() || !j.contains("error") || !j["error"].contains("code") ||
      !j["error"].contains("message"))
    return "(no JSON error: " + (r ? r->body : std::string("no response")) + ")";
  return j["error"]["code"];
}

}  // namespace reebdex::testing
