// A `reebdex reindex` killed part way leaves every collection whole (issue 14, item 5), against
// real files and the real binary killed with SIGKILL: at 20, 50 and 70 % of a full reindex's
// time, at three random points, and just before its Nth write of the index file for N from 1 to
// past its last (the tests' LD_PRELOAD fault library), each collection holds either all of its
// old charts with its old settings or all of the new ones with the new settings, never a mix; a
// collection's swap is one transaction, so what it holds and the settings that say so change
// together. The write sweep must also catch the state between the two collections' swaps.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/pipeline/collection_settings.h"
#include "storage/model_index.h"
#include "support/command_run.h"
#include "support/http_testing.h"
#include "support/snapshot_equality.h"

extern char** environ;

namespace reebdex {
namespace {

using namespace testing;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kMeshes = std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/";

std::shared_ptr<const IndexSnapshot> snapshot_of(const std::string& db) {
  auto index = ModelIndex::open(db);
  EXPECT_TRUE(index) << index.error().message;
  return index ? (*index)->snapshot() : nullptr;
}

bool same_charts(const CollectionSnapshot& a, const CollectionSnapshot& b) {
  if (a.models.ids() != b.models.ids()) return false;
  for (std::size_t m = 0; m < a.models.size(); ++m)
    if (!same_set(a.models.charts(m), b.models.charts(m))) return false;
  return true;
}

// `reebdex reindex` on `db`, killed after `after` (or left to finish when after is negative),
// or, with `environment`, as that says (the fault library's). Whether it finished, in `finished`.
void reindex_killed_after(const std::string& db, double after_seconds,
                          const std::vector<std::string>& environment = {},
                          bool* finished = nullptr) {
  std::vector<std::string> args = {REEBDEX_BINARY, "reindex",         "--db",      db,
                                   "--set",        "persistence=0.2", "--threads", "2"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> env_strings(
      environ, environ + [] {
        std::size_t n = 0;
        while (environ[n]) ++n;
        return n;
      }());
  env_strings.insert(env_strings.end(), environment.begin(), environment.end());
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  ASSERT_EQ(posix_spawn(&pid, REEBDEX_BINARY, &actions, nullptr, argv.data(), envp.data()), 0);
  posix_spawn_file_actions_destroy(&actions);
  if (after_seconds >= 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(after_seconds));
    ::kill(pid, SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  if (finished) *finished = WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

TEST(KilledReindex, LeavesEveryCollectionWhollyOldOrWhollyNew) {
  TempDir dir("reebdex-killed-reindex");
  const std::string db = dir.file("idx.db");
  for (const auto& [collection, names] :
       {std::pair<std::string, std::string>{"animals", "cat0 cat1 dog0 dog1 horse0 horse5"},
        {"people", "david0 david1 michael0 michael1 victoria0 victoria1"}}) {
    std::string paths;
    for (std::size_t at = 0; at < names.size();) {
      const std::size_t end = std::min(names.find(' ', at), names.size());
      paths += " " + kMeshes + names.substr(at, end - at) + ".off";
      at = end + 1;
    }
    ASSERT_EQ(run_reebdex("index --db " + db + " --collection " + collection + paths).exit_code, 0);
  }
  const auto before = snapshot_of(db);
  const std::string full = dir.file("full.db");
  fs::copy_file(db, full);
  const auto start = Clock::now();
  reindex_killed_after(full, -1);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const auto after = snapshot_of(full);
  ASSERT_TRUE(before && after);
  ASSERT_FALSE(same_charts(*before->find("animals"), *after->find("animals")))
      << "the new persistence must change the charts for this test to tell old from new";

  // The state of each collection after a kill: 0 wholly old, 1 wholly new, -1 a mix.
  const auto states_after = [&](const std::string& killed) {
    std::vector<int> states;
    const auto found = snapshot_of(killed);
    EXPECT_TRUE(found);
    if (!found) return states;
    for (const char* name : {"animals", "people"}) {
      const CollectionSnapshot& c = *found->find(name);
      const bool old_whole =
          same_charts(c, *before->find(name)) && setting_text(c.settings, "persistence") == "0.07";
      const bool new_whole =
          same_charts(c, *after->find(name)) && setting_text(c.settings, "persistence") == "0.2";
      states.push_back(old_whole ? 0 : new_whole ? 1 : -1);
    }
    return states;
  };
  const std::string killed = dir.file("killed.db");
  const auto fresh_copy = [&] {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(killed + suffix);
    fs::copy_file(db, killed);
  };

  std::mt19937 random(14);
  std::vector<double> shares = {0.2, 0.5, 0.7};
  for (int i = 0; i < 3; ++i)
    shares.push_back(std::uniform_real_distribution<>(0.05, 0.95)(random));
  int mixed = 0, new_collections = 0;
  for (double share : shares) {
    fresh_copy();
    reindex_killed_after(killed, share * seconds);
    for (int state : states_after(killed)) {
      EXPECT_NE(state, -1) << "a collection mixed after a kill at " << share * 100 << " %";
      mixed += state == -1;
      new_collections += state == 1;
    }
  }
  // Just before the Nth write of the index file, N = 1, 2, 4, 8, ... until a run finishes.
  const std::string control = dir.file("fault-control");
  const std::vector<std::string> faults = {std::string("LD_PRELOAD=") + REEBDEX_IO_FAULT_PRELOAD,
                                           "REEBDEX_FAULT_DB=" + killed,
                                           "REEBDEX_FAULT_CONTROL=" + control};
  int write_kills = 0, between_swaps = 0;
  bool finished = false;
  for (long n = 1; !finished && n < (1 << 20); n *= 2) {
    fresh_copy();
    std::ofstream(control) << "kill write " << n << "\n";
    reindex_killed_after(killed, -1, faults, &finished);
    if (finished) break;
    ++write_kills;
    const std::vector<int> states = states_after(killed);
    for (int state : states) EXPECT_NE(state, -1) << "a collection mixed after write " << n;
    between_swaps += states == std::vector<int>{1, 0} || states == std::vector<int>{0, 1};
  }
  EXPECT_TRUE(finished) << "the reindex never got past the fault library";
  EXPECT_GT(write_kills, 3);
  EXPECT_GT(between_swaps, 0) << "no kill landed between the two collections' swaps";
  std::printf(
      "full reindex %.1f s; %zu timed kills: %d of %zu collections new, %d mixed; %d kills "
      "at a write, %d between the two swaps\n",
      seconds, shares.size(), new_collections, 2 * shares.size(), mixed, write_kills,
      between_swaps);
}

}  // namespace
}  // namespace reebdex
