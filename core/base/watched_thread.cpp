#include "core/base/watched_thread.h"

#include <chrono>
#include <utility>

namespace reebdex {

WatchedThread::WatchedThread(const AnalysisDeadline& deadline,
                             std::function<void(const AnalysisDeadline&)> work)
    : deadline_(deadline),
      work_deadline_(deadline.with_hook([this] { return abandoned_.load(); })) {
  thread_ = std::thread([this, work = std::move(work)] {
    work(work_deadline_);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ended_ = true;
    }
    ended_signal_.notify_one();
  });
}

WatchedThread::~WatchedThread() {
  abandon();
  if (thread_.joinable()) thread_.join();
}

void WatchedThread::wait() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    // A time limit the work sees by itself (it has the same): only the hook's answer is passed
    // on, so that the work stops with the reason the starter has.
    while (!ended_signal_.wait_for(lock, std::chrono::milliseconds(20), [this] { return ended_; }))
      if (const auto why = deadline_.reached(); why && why->code == "analysis_cancelled") abandon();
  }
  if (thread_.joinable()) thread_.join();
}

}  // namespace reebdex
