#include "catalog/search_admission.h"

#include <algorithm>
#include <string>
#include <thread>

namespace reebdex {

int machine_cores() {
  return int(std::max(1u, std::thread::hardware_concurrency()));
}

SearchAdmission::Place::~Place() {
  if (admission_) admission_->leave();
}

int SearchAdmission::Place::threads() const {
  return admission_ ? admission_->share() : 1;
}

Result<SearchAdmission::Place> SearchAdmission::enter(const SearchLimits& limits) {
  const int running = limits.running > 0 ? limits.running : machine_cores();
  std::unique_lock lock(mutex_);
  const std::uint64_t waiting = next_ticket_ - admitted_;
  const bool must_wait = waiting > 0 || running_ >= running;
  if (must_wait && waiting >= std::uint64_t(std::max(0, limits.queued)))
    return make_error("overloaded", "the daemon is running " + std::to_string(running_) +
                                        " searches and " + std::to_string(waiting) +
                                        " more wait for a place: try again shortly");
  const std::uint64_t ticket = next_ticket_++;
  turn_.wait(lock, [&] { return ticket == admitted_ && running_ < running; });
  ++admitted_;
  ++running_;
  threads_ = limits.threads > 0 ? limits.threads : machine_cores();
  turn_.notify_all();  // the next ticket may fit too
  return Place(this);
}

void SearchAdmission::leave() {
  {
    std::lock_guard lock(mutex_);
    --running_;
  }
  turn_.notify_all();
}

int SearchAdmission::share() const {
  std::lock_guard lock(mutex_);
  return std::max(1, threads_ / std::max(1, running_));
}

int SearchAdmission::running() const {
  std::lock_guard lock(mutex_);
  return running_;
}

int SearchAdmission::waiting() const {
  std::lock_guard lock(mutex_);
  return int(next_ticket_ - admitted_);
}

}  // namespace reebdex
