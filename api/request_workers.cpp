#include "api/request_workers.h"

#include <algorithm>

namespace reebdex {

RequestWorkers::RequestWorkers(std::size_t workers, std::size_t unauthenticated, std::size_t queued,
                               std::size_t health)
    : workers_(std::make_unique<httplib::ThreadPool>(std::max<std::size_t>(1, workers))),
      health_(std::make_unique<httplib::ThreadPool>(std::max<std::size_t>(1, health))),
      unauthenticated_(std::max<std::size_t>(1, unauthenticated)),
      queued_(std::max<std::size_t>(1, queued)),
      unauthenticated_held_(std::make_shared<std::atomic<std::size_t>>(0)),
      keyed_waiting_(std::make_shared<std::atomic<std::size_t>>(0)) {}

bool RequestWorkers::submit(RequestClass kind, std::function<void()> job) {
  if (kind == RequestClass::health) {
    health_->enqueue(std::move(job));
    return true;
  }
  if (kind == RequestClass::keyed) {
    // Counted from the queueing to the start: the workers serving keyed requests are not bounded
    // here (they are the pool), those waiting for them are.
    if (keyed_waiting_->fetch_add(1) >= queued_) {
      keyed_waiting_->fetch_sub(1);
      return false;
    }
    workers_->enqueue([waiting = keyed_waiting_, job = std::move(job)] {
      waiting->fetch_sub(1);
      job();
    });
    return true;
  }
  // A place is taken when the request is queued and given back when it has been served.
  if (unauthenticated_held_->fetch_add(1) >= unauthenticated_) {
    unauthenticated_held_->fetch_sub(1);
    return false;
  }
  workers_->enqueue([held = unauthenticated_held_, job = std::move(job)] {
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
