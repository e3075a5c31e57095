// ModelIndex on a real SQLite file whose writes and syncs fail on demand (a real VFS wrapping
// the unix one, registered as the default: tests/support/faulty_vfs.h). For put_model and
// delete_model, every write and every sync the operation performs is failed in turn (from that
// call on, as a full disk or a dead device would): each failure is a clean error value
// ("storage_full" for SQLITE_FULL, "storage_error" for an I/O error), the published snapshot is
// the one from before, the same ModelIndex accepts writes again once the fault clears, and the
// file, closed and audited with raw SQLite, passes integrity_check and holds exactly the
// acknowledged models, none half-written. A process that dies right after such a failure (no
// clean close) leaves a file in which the failed write is absent or whole, never partial.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <set>

#include "core/mesh/mesh_writing.h"
#include "storage/model_index.h"
#include "support/faulty_vfs.h"
#include "support/index_audit.h"
#include "support/shapes.h"

namespace reebdex {
namespace {

namespace fs = std::filesystem;
using testing::FaultyCall;
using testing::FaultyVfs;

const std::string kCollection = "c";

struct Sample {
  std::string id, bytes;
  MeshAnalysis analysis;
};

// Small generated shapes, so that sweeping every write of a put stays quick (a few dozen writes:
// the row, its mesh on overflow pages, the charts, the indexes).
Sample generated(const std::string& id, const TriangleMesh& mesh) {
  Sample s{id, off_text(mesh), {}};
  Result<MeshAnalysis> a = analyse_mesh_bytes(s.bytes, MeshFormat::off);
  EXPECT_TRUE(a) << id << ": " << a.error().message;
  if (a) s.analysis = std::move(*a);
  return s;
}

// One way of failing: which call, with which SQLite code, and the error code it must become.
struct Fault {
  FaultyCall call;
  int sqlite_code;
  std::string expected;
  std::string name;
};

const std::vector<Fault>& faults() {
  static const std::vector<Fault> kFaults = {
      {FaultyCall::write, SQLITE_FULL, "storage_full", "full disk on write"},
      {FaultyCall::write, SQLITE_IOERR_WRITE, "storage_error", "I/O error on write"},
      {FaultyCall::sync, SQLITE_IOERR_FSYNC, "storage_error", "I/O error on sync"},
  };
  return kFaults;
}

using Operation = std::function<Result<bool>(ModelIndex&)>;

class IoFailures : public ::testing::Test {
 protected:
  // Four shapes: two in the starting file, one added by the operation, one written after.
  static void SetUpTestSuite() {
    samples_ = new std::vector<Sample>();
    samples_->push_back(generated("sphere", shapes::icosphere(3)));
    samples_->push_back(generated("limbs2", shapes::body_with_limbs(2, 6)));
    samples_->push_back(generated("limbs4", shapes::body_with_limbs(4, 6)));
    samples_->push_back(generated("genus1", shapes::genus_surface(1, 5)));
  }
  static void TearDownTestSuite() {
    delete samples_;
    samples_ = nullptr;
  }
  static const Sample& sample(std::size_t i) { return (*samples_)[i]; }
  static ModelToStore to_store(const Sample& s) {
    return {s.id, "", s.bytes, MeshFormat::off, &s.analysis};
  }

  // The operations swept: adding limbs4, deleting sphere.
  static Result<bool> put_limbs4(ModelIndex& index) {
    auto done = index.put_model(kCollection, to_store(sample(2)), false);
    if (!done) return done.error();
    return true;
  }
  static Result<bool> delete_sphere(ModelIndex& index) {
    return index.delete_model(kCollection, "sphere");
  }

  // The starting file: collection c with cat0 and dog0, cleanly closed (no WAL left).
  void SetUp() override {
    const std::string prefix = ::testing::TempDir() + "reebdex_io_" + std::to_string(getpid()) +
                               "_" +
                               ::testing::UnitTest::GetInstance()->current_test_info()->name();
    start_ = prefix + "_start.db";
    work_ = prefix + "_work.db";
    scratch_ = prefix + "_audit.db";
    remove_files(start_);
    auto index = open(start_);
    ASSERT_TRUE(index);
    ASSERT_TRUE(index->create_collection(kCollection));
    for (std::size_t i : {0u, 1u})
      ASSERT_TRUE(index->put_model(kCollection, to_store(sample(i)), false));
  }
  void TearDown() override {
    for (const std::string& p : {start_, work_, scratch_}) remove_files(p);
  }

  static void remove_files(const std::string& p) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(p + suffix);
  }
  static std::unique_ptr<ModelIndex> open(const std::string& path) {
    auto index = ModelIndex::open(path);
    EXPECT_TRUE(index) << index.error().code << ": " << index.error().message;
    return index ? std::move(*index) : nullptr;
  }
  // A fresh copy of the starting file, opened.
  std::unique_ptr<ModelIndex> open_work_copy() {
    remove_files(work_);
    fs::copy_file(start_, work_);
    return open(work_);
  }

  // The writes and syncs `operation` performs on a fresh copy of the starting file.
  std::pair<int, int> calls_of(const Operation& operation) {
    auto index = open_work_copy();
    vfs_.reset_counts();
    EXPECT_TRUE(operation(*index));
    return {vfs_.writes(), vfs_.syncs()};
  }

  // The closed work file holds exactly `ids` in c, whole, and passes integrity_check.
  void expect_file_holds(const std::set<std::string>& ids, const std::string& context) {
    const testing::IndexAudit audit = testing::audit_index_file(work_, scratch_);
    ASSERT_EQ(audit.error, "") << context;
    EXPECT_EQ(audit.integrity, "ok") << context;
    EXPECT_EQ(audit.foreign_key_problems, 0) << context;
    EXPECT_TRUE(audit.half_written.empty()) << context << ": " << audit.half_written.front();
    EXPECT_EQ(audit.models.at(kCollection), ids) << context;
  }

  // Fails every call of `fault.call` from the nth on during `operation` on a fresh copy: a clean
  // error, the snapshot from before, and the same index then takes the operation and one more
  // write; closed, the file holds `after`.
  void fail_and_recover(const Operation& operation, const Fault& fault, int nth,
                        const std::set<std::string>& after, const std::string& context) {
    {
      auto index = open_work_copy();
      ASSERT_TRUE(index);
      const auto before = index->snapshot();
      vfs_.fail_from(fault.call, nth, fault.sqlite_code);
      const Result<bool> failed = operation(*index);
      EXPECT_GT(vfs_.failed(), 0) << context;
      vfs_.clear();
      ASSERT_FALSE(failed) << context << ": the operation succeeded";
      EXPECT_EQ(failed.error().code, fault.expected) << context << ": " << failed.error().message;
      EXPECT_EQ(index->snapshot(), before) << context << ": a new snapshot was published";
      const Result<bool> retried = operation(*index);
      ASSERT_TRUE(retried) << context << ": " << retried.error().message;
      const auto put = index->put_model(kCollection, to_store(sample(3)), false);
      ASSERT_TRUE(put) << context << ": " << put.error().message;
      EXPECT_EQ(index->snapshot()->find(kCollection)->models.size(), after.size()) << context;
    }
    expect_file_holds(after, context);
  }

  // fail_and_recover for each call of `fault.call` the operation makes; returns their number.
  int sweep(const Operation& operation, const Fault& fault, const std::set<std::string>& after) {
    const auto [writes, syncs] = calls_of(operation);
    const int calls = fault.call == FaultyCall::write ? writes : syncs;
    EXPECT_GT(calls, 0) << fault.name;
    for (int nth = 1; nth <= calls && !HasFatalFailure(); ++nth)
      fail_and_recover(
          operation, fault, nth, after,
          fault.name + ", call " + std::to_string(nth) + " of " + std::to_string(calls));
    return calls;
  }

  FaultyVfs vfs_;
  std::string start_, work_, scratch_;
  static std::vector<Sample>* samples_;
};

std::vector<Sample>* IoFailures::samples_ = nullptr;

// Every write and sync of adding a model, failed in turn, three ways.
TEST_F(IoFailures, FailedPutModelChangesNothingAndTheIndexRecovers) {
  for (const Fault& fault : faults()) {
    const int calls = sweep(put_limbs4, fault, {"sphere", "limbs2", "limbs4", "genus1"});
    std::printf("put_model, %s: %d calls failed in turn\n", fault.name.c_str(), calls);
  }
}

// Every write and sync of deleting a model, failed in turn, three ways.
TEST_F(IoFailures, FailedDeleteModelChangesNothingAndTheIndexRecovers) {
  for (const Fault& fault : faults()) {
    const int calls = sweep(delete_sphere, fault, {"limbs2", "genus1"});
    std::printf("delete_model, %s: %d calls failed in turn\n", fault.name.c_str(), calls);
  }
}

// A process that dies (no clean close, no checkpoint) right after a failed put_model: the WAL
// may hold frames of the failed transaction, written but never synced. Recovery must give the
// file without the model or with all of it: with a failed sync the commit frame may well be in
// the WAL, so an unacknowledged model can appear after a crash (the documented guarantee).
TEST_F(IoFailures, ProcessDyingAfterAFailedPutLeavesTheModelAbsentOrWhole) {
  const std::size_t limbs4_charts = sample(2).analysis.signature.charts.size();
  for (const Fault& fault : faults()) {
    const auto [writes, syncs] = calls_of(put_limbs4);
    const int calls = fault.call == FaultyCall::write ? writes : syncs;
    int appeared = 0;
    for (int nth = 1; nth <= calls; ++nth) {
      const std::string context = fault.name + ", call " + std::to_string(nth);
      remove_files(work_);
      fs::copy_file(start_, work_);
      const pid_t child = fork();
      ASSERT_GE(child, 0);
      if (child == 0) {
        auto index = ModelIndex::open(work_);
        if (!index) _exit(2);
        vfs_.fail_from(fault.call, nth, fault.sqlite_code);
        const bool stored = bool(put_limbs4(**index));
        (void)index->release();  // never closed: the process just ends
        _exit(stored ? 3 : 0);
      }
      int status = 0;
      ASSERT_EQ(waitpid(child, &status, 0), child);
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << context << ": " << status;

      const testing::IndexAudit audit = testing::audit_index_file(work_, scratch_);
      ASSERT_EQ(audit.error, "") << context;
      EXPECT_EQ(audit.integrity, "ok") << context;
      EXPECT_TRUE(audit.half_written.empty()) << context << ": " << audit.half_written.front();
      const std::set<std::string>& ids = audit.models.at(kCollection);
      const bool present = ids.count("limbs4") > 0;
      appeared += present;
      EXPECT_EQ(ids.size(), present ? 3u : 2u) << context;
      if (present) {
        EXPECT_EQ(audit.charts.at(kCollection + "/limbs4"), int(limbs4_charts)) << context;
      }

      auto index = open(work_);  // the index itself recovers the file the same way
      ASSERT_TRUE(index) << context;
      EXPECT_EQ(index->snapshot()->find(kCollection)->models.size(), ids.size()) << context;
      if (present) {
        auto mesh = index->mesh(kCollection, "limbs4");
        ASSERT_TRUE(mesh) << context;
        EXPECT_EQ(mesh->bytes, sample(2).bytes) << context;
      }
    }
    std::printf("%s, then the process dies: the model appeared after %d of %d failures\n",
                fault.name.c_str(), appeared, calls);
  }
}

}  // namespace
}  // namespace reebdex
