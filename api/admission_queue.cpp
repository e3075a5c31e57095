#include "api/admission_queue.h"

#include <algorithm>

namespace reebdex {

AdmissionQueue::AdmissionQueue(int capacity) : capacity_(std::max(1, capacity)) {}

AdmissionQueue::Place::Place(AdmissionQueue& queue) : queue_(queue) {
  queue_.enter();
}

AdmissionQueue::Place::~Place() {
  queue_.leave();
}

void AdmissionQueue::enter() {
  std::unique_lock lock(mutex_);
  const std::uint64_t ticket = next_ticket_++;
  turn_.wait(lock, [&] { return ticket == admitted_ && inside_ < capacity_; });
  ++admitted_;
  ++inside_;
  turn_.notify_all();  // the next ticket may fit too
}

void AdmissionQueue::leave() {
  {
    std::lock_guard lock(mutex_);
    --inside_;
  }
  turn_.notify_all();
}

int AdmissionQueue::waiting() const {
  std::lock_guard lock(mutex_);
  return int(next_ticket_ - admitted_);
}

int AdmissionQueue::inside() const {
  std::lock_guard lock(mutex_);
  return inside_;
}

}  // namespace reebdex
