#include "catalog/import_tasks.h"

#include <malloc.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <random>
#include <system_error>

#include "storage/not_found_errors.h"

namespace reebdex {
namespace {

using Clock = std::chrono::steady_clock;

// Ended tasks kept for their reports; the oldest go first.
constexpr std::size_t kKeptTasks = 100;
// The memory of a task's meshes is given back to the system at its end from this many bytes on.
constexpr std::size_t kTrimAfterBytes = std::size_t(1) << 20;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// 64 random bits (std::random_device reads the system's randomness): tasks live only as long as
// their daemon, so a counter would start again after a restart and give a client that follows
// an old task's URL another import's report.
std::string random_task_id() {
  std::random_device device;
  const std::uint64_t bits = std::uint64_t(device()) << 32 | device();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(bits));
  return std::string("import-") + hex;
}

std::size_t bytes_of(const std::vector<ModelUpload>& meshes) {
  std::size_t bytes = 0;
  for (const ModelUpload& m : meshes) bytes += m.bytes.size();
  return bytes;
}

}  // namespace

const char* task_state_name(TaskState state) {
  switch (state) {
    case TaskState::running:
      return "running";
    case TaskState::done:
      return "done";
    case TaskState::cancelled:
      return "cancelled";
  }
  return "unknown";
}

struct ImportTasks::Task {
  std::string id, collection, collection_uid;
  std::vector<ModelUpload> meshes;   // emptied when the task ends
  std::size_t total = 0, bytes = 0;  // meshes.size() and their bytes when it began
  std::atomic<std::size_t> held{0};  // bytes of the meshes not yet stored nor released
  Clock::time_point started = Clock::now(), ended;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> cancelled{false};
  mutable std::mutex mutex;  // guards what follows
  std::condition_variable finished;
  TaskState state = TaskState::running;
  std::size_t done = 0, failed = 0;
  std::vector<ImportFailure> failures;
  std::thread runner;

  bool has_ended() const {
    std::lock_guard<std::mutex> lock(mutex);
    return state != TaskState::running;
  }

  TaskReport report() const {
    std::lock_guard<std::mutex> lock(mutex);
    TaskReport r;
    r.id = id;
    r.collection = collection;
    r.state = state;
    r.total = total;
    r.done = done;
    r.failed = failed;
    r.failures = failures;
    r.seconds = seconds_between(started, state == TaskState::running ? Clock::now() : ended);
    const std::size_t handled = done + failed;
    if (r.seconds > 0) r.models_per_second = double(handled) / r.seconds;
    if (state == TaskState::running && handled > 0 && r.models_per_second > 0)
      r.eta_seconds = double(r.total - handled) / r.models_per_second;
    return r;
  }
};

ImportTasks::ImportTasks(Catalog& catalog, int workers)
    : catalog_(catalog), workers_(std::max(1, workers)) {}

ImportTasks::~ImportTasks() {
  stop();
}

Result<TaskReport> ImportTasks::start(const std::string& collection,
                                      std::vector<ModelUpload> meshes) {
  if (auto missing = catalog_.check_collection(collection)) return *missing;
  auto task = std::make_shared<Task>();
  task->collection = catalog_.resolved(collection);
  // The collection it writes to, named by its identity: should it be deleted and another made
  // with its name, every write left is refused rather than landing in the new one.
  const auto target = catalog_.index().snapshot()->find(task->collection);
  if (!target) return collection_not_found(task->collection);
  task->collection_uid = target->uid;
  task->meshes = std::move(meshes);
  task->total = task->meshes.size();
  task->bytes = bytes_of(task->meshes);
  task->held = task->bytes;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // Ended tasks beyond the kept number go, oldest first.
    std::vector<std::shared_ptr<Task>> ended;
    for (const auto& [id, t] : tasks_)
      if (t->has_ended()) ended.push_back(t);
    if (tasks_.size() - ended.size() >= kMaxRunningImports)
      return make_error("imports_busy", std::to_string(kMaxRunningImports) +
                                            " imports are running: wait for one to end");
    do task->id = random_task_id();
    while (tasks_.count(task->id));
    std::sort(ended.begin(), ended.end(),
              [](const auto& a, const auto& b) { return a->started < b->started; });
    const std::size_t excess = ended.size() >= kKeptTasks ? ended.size() - kKeptTasks + 1 : 0;
    for (std::size_t i = 0; i < excess; ++i) {
      ended[i]->runner.join();  // it has ended: this returns at once
      tasks_.erase(ended[i]->id);
    }
    // Started under the lock, so that stop() never sees a task whose thread is not yet set; a
    // thread that cannot start leaves no task behind.
    Task& running = *task;
    try {
      task->runner = std::thread([this, &running] { run(running); });
    } catch (const std::system_error& e) {
      return make_error("imports_busy", std::string("no thread for the import: ") + e.what());
    }
    tasks_[task->id] = task;
  }
  return task->report();
}

void ImportTasks::run(Task& task) {
  const auto work = [&] {
    for (;;) {
      if (task.cancelled) return;
      const std::size_t at = task.next++;
      if (at >= task.meshes.size()) return;
      ModelUpload& mesh = task.meshes[at];
      const std::string id = mesh.id;
      const std::size_t bytes = mesh.bytes.size();
      Result<StoredModel> stored =
          catalog_.put_model(task.collection, std::move(mesh), true, task.collection_uid);
      mesh = ModelUpload{};  // its bytes are no longer needed
      task.held -= bytes;
      std::lock_guard<std::mutex> lock(task.mutex);
      if (stored) {
        ++task.done;
      } else {
        ++task.failed;
        task.failures.push_back({id, stored.error().code, stored.error().message});
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (int w = 1; w < workers_; ++w) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // Fewer workers than asked (the machine is out of threads): those started do the work.
  }
  work();
  for (std::thread& t : pool) t.join();
  // The meshes no worker took (all of them but a few, for a task cancelled early) go now: an
  // ended task is kept for its report only, and the last kKeptTasks of them must not keep their
  // bodies. The memory of a large import goes back to the system at once, since the daemon's
  // malloc keeps up to 1 GiB of freed memory otherwise (server/main.cpp).
  std::vector<ModelUpload>().swap(task.meshes);
  task.held = 0;
  if (task.bytes >= kTrimAfterBytes) malloc_trim(0);
  std::lock_guard<std::mutex> lock(task.mutex);
  task.state = task.cancelled && task.done + task.failed < task.total ? TaskState::cancelled
                                                                      : TaskState::done;
  task.ended = Clock::now();
  task.finished.notify_all();
}

std::shared_ptr<ImportTasks::Task> ImportTasks::find(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = tasks_.find(id);
  return found == tasks_.end() ? nullptr : found->second;
}

Result<TaskReport> ImportTasks::report(const std::string& id) const {
  const auto task = find(id);
  if (!task) return make_error("task_not_found", "no task " + id);
  return task->report();
}

std::vector<TaskReport> ImportTasks::reports() const {
  std::vector<std::shared_ptr<Task>> all;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, t] : tasks_) all.push_back(t);
  }
  std::sort(all.begin(), all.end(),
            [](const auto& a, const auto& b) { return a->started > b->started; });
  std::vector<TaskReport> out;
  for (const auto& t : all) out.push_back(t->report());
  return out;
}

Result<TaskReport> ImportTasks::cancel(const std::string& id) {
  const auto task = find(id);
  if (!task) return make_error("task_not_found", "no task " + id);
  task->cancelled = true;
  std::unique_lock<std::mutex> lock(task->mutex);
  task->finished.wait(lock, [&] { return task->state != TaskState::running; });
  lock.unlock();
  return task->report();
}

std::size_t ImportTasks::held_bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t bytes = 0;
  for (const auto& [id, t] : tasks_) bytes += t->held;
  return bytes;
}

void ImportTasks::stop() {
  std::vector<std::shared_ptr<Task>> all;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, t] : tasks_) all.push_back(t);
  }
  for (const auto& t : all) t->cancelled = true;
  for (const auto& t : all)
    if (t->runner.joinable()) t->runner.join();
}

}  // namespace reebdex
