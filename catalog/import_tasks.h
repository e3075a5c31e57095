// Bulk imports as tasks (docs/api.md, Imports): many meshes stored into one collection in the
// background, each analysed with the collection's settings and written in its own transaction,
// so that a model counted done is committed (and survives kill -9). The daemon's tasks live as
// long as the daemon (they are not stored); their models are. Knows nothing of HTTP.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "catalog/catalog.h"

namespace reebdex {

struct ImportFailure {
  std::string id, code, message;
};

enum class TaskState { running, done, cancelled };
const char* task_state_name(TaskState state);

// A task as it stands: counts, the failures with their codes, rate and the time left.
struct TaskReport {
  std::string id, collection;
  TaskState state = TaskState::running;
  std::size_t total = 0, done = 0, failed = 0;
  std::vector<ImportFailure> failures;  // in the order they happened
  double seconds = 0;                   // since the task began (to its end, once ended)
  double models_per_second = 0;         // done and failed alike
  std::optional<double> eta_seconds;    // while running, once a model has been handled
};

// Imports running at once, at most: each holds its whole body in memory until it is stored.
constexpr std::size_t kMaxRunningImports = 4;

class ImportTasks {
 public:
  // `workers` meshes at a time per task (each takes an analysis slot of the catalog's analyser).
  ImportTasks(Catalog& catalog, int workers);
  ~ImportTasks();  // cancels every task and waits for it
  ImportTasks(const ImportTasks&) = delete;
  ImportTasks& operator=(const ImportTasks&) = delete;

  // "collection_not_found" before anything starts; an alias is resolved once, here, so that
  // the whole import goes to one collection. Models of an id already there are replaced.
  // "imports_busy" while kMaxRunningImports run (each holds its meshes in memory).
  Result<TaskReport> start(const std::string& collection, std::vector<ModelUpload> meshes);
  // Ids are "import-" and 16 random hex digits, never those of a task of an earlier daemon.
  Result<TaskReport> report(const std::string& id) const;  // "task_not_found"
  std::vector<TaskReport> reports() const;                 // newest first
  // Takes no further mesh; those being analysed or written finish (and count). The task's report
  // once it has stopped.
  Result<TaskReport> cancel(const std::string& id);
  // Cancels every task and waits for them (before the index closes).
  void stop();
  // Bytes of meshes the tasks hold: those not yet stored of running tasks. An ended task holds
  // none (a cancelled one lets go of the meshes it did not take), though it is kept for its
  // report.
  std::size_t held_bytes() const;

 private:
  struct Task;
  void run(Task& task);
  std::shared_ptr<Task> find(const std::string& id) const;

  Catalog& catalog_;
  const int workers_;
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Task>> tasks_;  // by id; the last kKeptTasks ended kept
};

}  // namespace reebdex
