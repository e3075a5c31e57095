// The real daemon killed with SIGKILL at random moments of a bulk ingest of TOSCA meshes, 25
// rounds on one index file. Ten kills come from a timer (landing during a request before its
// commit, after a commit before its reply, or between requests); ten from the fault library
// (tests/support/io_fault_preload) just before a random write of the index or one of its
// fsyncs; five during the shutdown checkpoint of a SIGTERM. After each kill the file (a copy,
// audited with raw SQLite) passes integrity_check, holds every model acknowledged with 201,
// whole, plus at most the one whose request was cut off (absent or whole), and nothing
// half-written; the restarted daemon lists them, its collection stats agree with the rows, each
// GET is complete, and a search with a mesh acknowledged in the round finds it at rank 1,
// distance 0. The RNG seed is printed (REEBDEX_CRASH_SEED=... repeats a run's choices).
#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>

#include "storage/model_index.h"
#include "support/faulty_daemon.h"
#include "support/index_audit.h"

namespace {

using nlohmann::json;
using reebdex::testing::body_json;
using reebdex::testing::error_code;
using reebdex::testing::FaultyDaemonFolder;

constexpr int kRounds = 25;
const std::string kCollection = "tosca";

std::string label_of(const std::string& name) {
  return name.substr(0, name.find_first_of("0123456789"));
}

// What a 201 said about a model, checked against every later view of it.
struct Acknowledged {
  int charts = 0, vertices = 0;
  std::string content_hash;
};

// One client posting meshes, in order, until the daemon stops answering.
class Ingest {
 public:
  Ingest(const reebdex::testing::Daemon& daemon, std::vector<std::string> names,
         std::vector<int> pauses_ms)
      : client_(FaultyDaemonFolder::client(daemon)),
        names_(std::move(names)),
        pauses_ms_(std::move(pauses_ms)) {
    thread_ = std::thread([this] { run(); });
  }
  ~Ingest() { finish(); }

  void finish() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  // After finish(): the answers.
  const std::map<std::string, Acknowledged>& acknowledged() const { return acknowledged_; }
  const std::string& cut_off() const { return cut_off_; }  // posted, never answered
  std::size_t consumed() const { return next_; }

 private:
  void run() {
    for (; !stop_ && next_ < names_.size(); ++next_) {
      const std::string& name = names_[next_];
      auto r = client_->Post("/v1/collections/" + kCollection + "/models?format=off&id=" + name +
                                 "&label=" + label_of(name),
                             reebdex::testing::tosca_mesh(name), "application/octet-stream");
      if (!r) {
        cut_off_ = name;
        ++next_;
        return;
      }
      EXPECT_EQ(r->status, 201) << name << ": " << r->body;
      const json j = body_json(r);
      if (r->status == 201)
        acknowledged_[name] = {int(j["charts"].size()), j["vertices"].get<int>(),
                               j["content_hash"].get<std::string>()};
      std::this_thread::sleep_for(std::chrono::milliseconds(pauses_ms_[next_ % pauses_ms_.size()]));
    }
  }

  std::unique_ptr<httplib::Client> client_;
  std::vector<std::string> names_;
  std::vector<int> pauses_ms_;
  std::atomic<bool> stop_{false};
  std::size_t next_ = 0;
  std::map<std::string, Acknowledged> acknowledged_;
  std::string cut_off_;
  std::thread thread_;
};

std::uint32_t seed() {
  if (const char* given = std::getenv("REEBDEX_CRASH_SEED"))
    return std::uint32_t(std::stoul(given));
  return std::random_device()();
}

// How a round ends: a SIGKILL from a timer; a SIGKILL from the fault library just before a
// random write of the index (the WAL, during the transaction's commit) or before one of its
// fsyncs (the commit's, or the WAL header's after a restart); or a SIGTERM whose shutdown
// checkpoint (pages copied from the WAL into the database file) is killed at a random write.
enum class Ending { timer, at_write, at_sync, at_checkpoint };

Ending ending_of(int round) {
  constexpr Ending kCycle[] = {Ending::timer, Ending::at_write, Ending::timer, Ending::at_sync,
                               Ending::at_checkpoint};
  return kCycle[round % 5];
}

class CrashRecovery : public ::testing::Test {
 protected:
  // Ingests until the round's ending; returns where the daemon died (for a timer: decided
  // later, from what the file holds) and the fault library's plan, if any.
  std::pair<std::string, std::string> end_round(Ending ending, Ingest& ingest) {
    switch (ending) {
      case Ending::timer:
        std::this_thread::sleep_for(std::chrono::milliseconds(20 + random() % 280));
        daemon->stop(SIGKILL);
        return {"", ""};
      case Ending::at_write:
      case Ending::at_sync:
        return {ending == Ending::at_write ? "killed at a write of the index"
                                           : "killed at a sync of the index",
                wait_for_kill()};
      case Ending::at_checkpoint: {
        std::this_thread::sleep_for(std::chrono::milliseconds(50 + random() % 200));
        ingest.finish();
        const std::string plan = "kill dbwrite " + std::to_string(1 + random() % 60);
        folder.arm(plan);
        const bool killed = daemon->stop(SIGTERM) != 0;
        return {killed ? "killed in the shutdown checkpoint"
                       : "not killed: the shutdown checkpoint made fewer writes",
                plan};
      }
    }
    return {"", ""};
  }
  // The daemon dies of the plan armed before the round (set in arm_round).
  std::string wait_for_kill() {
    EXPECT_EQ(daemon->wait_exit(std::chrono::seconds(60)), -1) << "not killed at " << plan_;
    return plan_;
  }
  void arm_round(Ending ending) {
    plan_.clear();
    if (ending == Ending::at_write) plan_ = "kill write " + std::to_string(1 + random() % 80);
    if (ending == Ending::at_sync) plan_ = "kill sync " + std::to_string(1 + random() % 2);
    if (!plan_.empty()) folder.arm(plan_);
  }

  // The file after a kill: intact, holding what was acknowledged and perhaps the cut-off model.
  void audit_after_kill(const std::string& cut_off, bool* cut_off_stored) {
    const auto audit = reebdex::testing::audit_index_file(folder.db(), folder.file("audit.db"));
    ASSERT_EQ(audit.error, "");
    EXPECT_EQ(audit.integrity, "ok");
    EXPECT_EQ(audit.foreign_key_problems, 0);
    EXPECT_TRUE(audit.half_written.empty()) << audit.half_written.front();
    std::set<std::string> ids;
    if (audit.models.count(kCollection)) ids = audit.models.at(kCollection);
    *cut_off_stored = !cut_off.empty() && ids.erase(cut_off) > 0;
    std::set<std::string> expected;
    for (const auto& [id, ack] : stored) {
      expected.insert(id);
      EXPECT_EQ(audit.charts.at(kCollection + "/" + id), ack.charts) << id;
    }
    EXPECT_EQ(ids, expected) << "stored models differ from the acknowledged ones";
  }

  // A model committed but never acknowledged: from now on it must be there, whole, like the
  // acknowledged ones.
  void adopt(httplib::Client& c, const std::string& id) {
    auto got = c.Get("/v1/collections/" + kCollection + "/models/" + id);
    ASSERT_TRUE(got);
    ASSERT_EQ(got->status, 200) << got->body;
    const json j = body_json(got);
    stored[id] = {int(j["charts"].size()), j["vertices"].get<int>(),
                  j["content_hash"].get<std::string>()};
    EXPECT_EQ(j["content_hash"], reebdex::sha256_hex(reebdex::testing::tosca_mesh(id)));
  }
  // The restarted daemon's view: listing, stats, each model, and a search for `query`.
  void check_daemon(httplib::Client& c, const std::string& query) {
    auto listed = c.Get("/v1/collections/" + kCollection + "/models?limit=1000");
    ASSERT_TRUE(listed);
    ASSERT_EQ(listed->status, 200) << listed->body;
    std::set<std::string> ids;
    const json page = body_json(listed);
    for (const json& m : page["results"]) ids.insert(m["id"].get<std::string>());
    EXPECT_EQ(ids.size(), stored.size());
    int charts = 0;
    for (const auto& [id, ack] : stored) {
      EXPECT_TRUE(ids.count(id)) << id << " is not listed";
      auto got = c.Get("/v1/collections/" + kCollection + "/models/" + id);
      ASSERT_TRUE(got);
      ASSERT_EQ(got->status, 200) << id << ": " << got->body;
      const json j = body_json(got);
      EXPECT_EQ(j["charts"].size(), std::size_t(ack.charts)) << id;
      EXPECT_EQ(j["vertices"], ack.vertices) << id;
      EXPECT_EQ(j["content_hash"], ack.content_hash) << id;
      charts += ack.charts;
    }
    auto stats = c.Get("/v1/collections/" + kCollection);
    ASSERT_TRUE(stats);
    EXPECT_EQ(body_json(stats)["models"], stored.size());
    EXPECT_EQ(body_json(stats)["charts"], charts);
    if (query.empty()) return;
    const std::string bytes = reebdex::testing::tosca_mesh(query);
    auto mesh = c.Get("/v1/collections/" + kCollection + "/models/" + query + "/mesh");
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(mesh->body == bytes) << query << ": the stored mesh differs from the upload";
    auto found = c.Post("/v1/collections/" + kCollection + "/search?k=3&format=off", bytes,
                        "application/octet-stream");
    ASSERT_TRUE(found);
    ASSERT_EQ(found->status, 200) << found->body;
    const json first = body_json(found)["results"][0];
    EXPECT_EQ(first["id"], query);
    EXPECT_EQ(first["distance"].get<double>(), 0.0) << query;
  }

  // One round: ingest from names[next] on until the round's ending, audit the file, restart,
  // check the daemon.
  void run_round(int round) {
    const Ending ending = ending_of(round);
    arm_round(ending);
    std::vector<int> pauses(8);
    for (int& p : pauses) p = int(random() % 40);
    Ingest ingest(*daemon, {names.begin() + long(next), names.end()}, pauses);
    auto [phase, plan] = end_round(ending, ingest);
    ingest.finish();
    folder.disarm();
    next += ingest.consumed();
    for (const auto& [id, ack] : ingest.acknowledged()) stored[id] = ack;

    bool cut_off_stored = false;
    audit_after_kill(ingest.cut_off(), &cut_off_stored);
    if (ending == Ending::timer)
      phase = ingest.cut_off().empty() ? "killed between requests"
              : cut_off_stored         ? "killed after a commit, before its reply"
                                       : "killed during a request, before its commit";
    ++kills[phase];
    cut_off_stored_count += cut_off_stored;
    std::printf("round %2d: %s%s; %zu acknowledged, cut off: %s\n", round, phase.c_str(),
                plan.empty() ? "" : (" (" + plan + ")").c_str(), ingest.acknowledged().size(),
                ingest.cut_off().empty()
                    ? "none"
                    : (ingest.cut_off() + (cut_off_stored ? " (stored)" : " (absent)")).c_str());

    daemon = folder.start();
    ASSERT_GT(daemon->port(), 0);
    auto c = FaultyDaemonFolder::client(*daemon);
    if (cut_off_stored) adopt(*c, ingest.cut_off());
    const std::string query =
        ingest.acknowledged().empty() ? "" : ingest.acknowledged().rbegin()->first;
    check_daemon(*c, query);
  }

  FaultyDaemonFolder folder{"crash"};
  std::unique_ptr<reebdex::testing::Daemon> daemon;
  std::mt19937 random;
  std::vector<std::string> names;  // shuffled; each posted once
  std::size_t next = 0, cut_off_stored_count = 0;
  std::map<std::string, Acknowledged> stored;  // every model the file must hold
  std::map<std::string, int> kills;            // rounds by where the daemon died
  std::string plan_;
};

// 25 rounds on one file; each round's kill and checks in run_round.
TEST_F(CrashRecovery, KilledAtRandomMomentsTheIndexKeepsEveryAcknowledgedModelWhole) {
  const std::uint32_t the_seed = seed();
  std::printf("REEBDEX_CRASH_SEED=%u\n", the_seed);
  random.seed(the_seed);
  names = reebdex::testing::tosca_names();
  ASSERT_GE(names.size(), 90u);
  std::shuffle(names.begin(), names.end(), random);

  daemon = folder.start();
  auto c = FaultyDaemonFolder::client(*daemon);
  auto made = c->Post("/v1/collections", json{{"name", kCollection}}.dump(), "application/json");
  ASSERT_TRUE(made);
  ASSERT_EQ(made->status, 201) << made->body;
  int rounds = 0;
  for (; rounds < kRounds && next < names.size() && !HasFatalFailure(); ++rounds) run_round(rounds);
  EXPECT_EQ(rounds, kRounds) << "the meshes ran out";
  EXPECT_EQ(daemon->stop(), 0) << daemon->log();
  const auto audit = reebdex::testing::audit_index_file(folder.db(), folder.file("audit.db"));
  EXPECT_EQ(audit.integrity, "ok");
  std::printf("%d rounds, %zu meshes posted, %zu models stored (%zu committed but cut off)\n",
              rounds, next, stored.size(), cut_off_stored_count);
  for (const auto& [phase, count] : kills) std::printf("  %s: %d\n", phase.c_str(), count);
}

}  // namespace
