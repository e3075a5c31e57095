// The real daemon on a real index file in a fresh folder, with the I/O fault library
// (tests/support/io_fault_preload) preloaded: arm() makes the daemon's Nth write or sync of the
// index fail, or kills the daemon just before it; disarm() lets every call through again. The
// daemon itself contains no fault injection. Plus the TOSCA mesh names.
#pragma once

#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/daemon_process.h"
#include "support/http_testing.h"

namespace reebdex::testing {

inline const std::string kToscaMeshes =
    std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes";

// The TOSCA mesh names (cat0, ...), sorted (tosca_mesh() of http_testing.h reads one).
inline std::vector<std::string> tosca_names() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(kToscaMeshes))
    if (entry.path().extension() == ".off") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}
class FaultyDaemonFolder {
 public:
  explicit FaultyDaemonFolder(const std::string& tag) {
    dir_ = std::filesystem::weakly_canonical(std::filesystem::path(::testing::TempDir()) /
                                             ("reebdex-" + tag + "-" + std::to_string(::getpid())));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~FaultyDaemonFolder() { std::filesystem::remove_all(dir_); }
  FaultyDaemonFolder(const FaultyDaemonFolder&) = delete;
  FaultyDaemonFolder& operator=(const FaultyDaemonFolder&) = delete;

  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::string db() const { return file("index.sqlite3"); }

  // `reebdex serve` on db() (loopback, port 0, no keys), the fault library preloaded.
  std::unique_ptr<Daemon> start() const {
    auto daemon = std::make_unique<Daemon>(
        std::vector<std::string>{"--db", db(), "--listen", "127.0.0.1:0", "--threads", "4"},
        file("daemon.log"),
        std::vector<std::string>{std::string("LD_PRELOAD=") + REEBDEX_IO_FAULT_PRELOAD,
                                 "REEBDEX_FAULT_DB=" + db(),
                                 "REEBDEX_FAULT_CONTROL=" + file("fault-control")});
    EXPECT_GT(daemon->port(), 0) << daemon->log();
    return daemon;
  }
  // One line of tests/support/io_fault_preload's control file ("fail write 1 ENOSPC", ...).
  void arm(const std::string& plan) const {
    const std::string temporary = file("fault-control.new");
    std::ofstream(temporary) << plan << "\n";
    std::filesystem::rename(temporary, file("fault-control"));  // never seen half-written
  }
  void disarm() const { std::filesystem::remove(file("fault-control")); }

  static std::unique_ptr<httplib::Client> client(const Daemon& daemon) {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", daemon.port());
    c->set_read_timeout(120, 0);
    c->set_write_timeout(120, 0);
    return c;
  }

 private:
  std::filesystem::path dir_;
};

}  // namespace reebdex::testing
