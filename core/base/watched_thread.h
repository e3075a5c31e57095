// Work on a thread of its own that stops with the deadline of the thread that started it. A
// deadline's hook may answer on its own thread only (the daemon's asks that thread's connection):
// the work gets the same time limit (which it sees by itself) with a hook of its own, which the
// starting thread turns true when its own hook says stop while it waits, or when it abandons the
// work.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

#include "core/base/analysis_deadline.h"

namespace reebdex {

class WatchedThread {
 public:
  // Starts `work` at once; throws std::system_error when no thread is to be had. `work` must not
  // throw (nothing may leave a thread).
  WatchedThread(const AnalysisDeadline& deadline,
                std::function<void(const AnalysisDeadline&)> work);
  // Abandons the work and joins it: no way out leaves the thread running.
  ~WatchedThread();
  WatchedThread(const WatchedThread&) = delete;
  WatchedThread& operator=(const WatchedThread&) = delete;

  // The work's deadline passes from now on (it sees that at its next check).
  void abandon() { abandoned_ = true; }
  // Waits for the work to end, checking the starting thread's deadline every 20 ms meanwhile
  // (abandoning the work once its hook says stop; the time limit the work sees itself), then
  // joins the thread.
  void wait();

 private:
  const AnalysisDeadline& deadline_;
  std::atomic<bool> abandoned_ = false;
  AnalysisDeadline work_deadline_;
  std::mutex mutex_;
  std::condition_variable ended_signal_;
  bool ended_ = false;
  std::thread thread_;
};

}  // namespace reebdex
