// Lets model writes through, or holds new ones back until the writes in flight are done: what a
// reindex closes for its last catch-up, so that writes that keep coming cannot keep it from ever
// finishing. Writers wait only while it is closed; the closer waits only for writers in flight.
#pragma once

#include <condition_variable>
#include <mutex>

namespace reebdex {

class WriteGate {
 public:
  // A write passing through: holds the gate open from entry to exit.
  class Passage {
   public:
    explicit Passage(WriteGate& gate) : gate_(gate) { gate_.enter(); }
    ~Passage() { gate_.leave(); }
    Passage(const Passage&) = delete;
    Passage& operator=(const Passage&) = delete;

   private:
    WriteGate& gate_;
  };

  // The gate closed from construction (once writes in flight are done) to destruction.
  class Closure {
   public:
    explicit Closure(WriteGate& gate) : gate_(gate) { gate_.close(); }
    ~Closure() { gate_.open(); }
    Closure(const Closure&) = delete;
    Closure& operator=(const Closure&) = delete;

   private:
    WriteGate& gate_;
  };

 private:
  void enter() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return closures_ == 0; });
    ++writers_;
  }
  void leave() {
    std::lock_guard<std::mutex> lock(mutex_);
    --writers_;
    changed_.notify_all();
  }
  void close() {
    std::unique_lock<std::mutex> lock(mutex_);
    ++closures_;
    changed_.wait(lock, [&] { return writers_ == 0; });
  }
  void open() {
    std::lock_guard<std::mutex> lock(mutex_);
    --closures_;
    changed_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  int writers_ = 0;
  int closures_ = 0;  // reindexes of different collections may close it at once
};

}  // namespace reebdex
