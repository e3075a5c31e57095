#include "api/request_workers.h"

#include <algorithm>

namespace reebdex {

RequestWorkers::RequestWorkers(std::size_t workers, std::size_t unauthenticated, std::size_t queued,
                               std::size_t health)
    : workers_(std::make_unique<httplib::ThreadPool>(std::max<std::size_t>(1, workers))),
      health_(std::make_unique<httplib::ThreadPool>(std::max<std::size_t>(1, health))),
      unauthenticated_(std::max<std::size_t>(1, unauthenticated)),
      // Counted from the queueing to the end, as the keyless ones: a count of those not yet
      // started would refuse a burst that idle workers had not woken up for yet.
      keyed_(std::max<std::size_t>(1, workers) + std::max<std::size_t>(1, queued)),
      unauthenticated_held_(std::make_shared<std::atomic<std::size_t>>(0)),
      keyed_held_(std::make_shared<std::atomic<std::size_t>>(0)) {}

bool RequestWorkers::submit(RequestClass kind, std::function<void()> job) {
  if (kind == RequestClass::health) {
    health_->enqueue(std::move(job));
    return true;
  }
  const bool keyed = kind == RequestClass::keyed;
  const auto& held = keyed ? keyed_held_ : unauthenticated_held_;
  // A place is taken when the request is queued and given back when it has been served.
  if (held->fetch_add(1) >= (keyed ? keyed_ : unauthenticated_)) {
    held->fetch_sub(1);
    return false;
  }
  workers_->enqueue([held, job = std::move(job)] {
    struct GiveBack {
      std::atomic<std::size_t>& held;
      ~GiveBack() { held.fetch_sub(1); }
    } give_back{*held};
    job();
  });
  return true;
}

void RequestWorkers::stop() {
  if (stopped_) return;
  stopped_ = true;
  health_->shutdown();
  workers_->shutdown();
}

}  // namespace reebdex
