// At most N holders at once, admitted in arrival order. The daemon's mesh analyses go through
// one: std::counting_semaphore wakes its waiters in no set order, and under a soak some requests
// waited 6 s while later ones went first.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace reebdex {

class AdmissionQueue {
 public:
  explicit AdmissionQueue(int capacity);

  // Holds a place from construction (blocking until admitted) to destruction.
  class Place {
   public:
    explicit Place(AdmissionQueue& queue);
    ~Place();
    Place(const Place&) = delete;
    Place& operator=(const Place&) = delete;

   private:
    AdmissionQueue& queue_;
  };

  int waiting() const;  // arrived, not yet admitted
  int inside() const;

 private:
  void enter();
  void leave();

  const int capacity_;
  mutable std::mutex mutex_;
  std::condition_variable turn_;
  std::uint64_t next_ticket_ = 0, admitted_ = 0;
  int inside_ = 0;
};

}  // namespace reebdex
