// The threads that serve requests whose head has arrived (api/waiting_connections.h), by who
// sends them. Clients with a key (or every client of a daemon without keys) share the workers;
// clients without a key, on a daemon that has keys, may hold only a few of them at once, and
// are refused past that rather than queued; /health and /ready have workers of their own, so
// that they answer however busy the rest is.
#pragma once

#include <httplib.h>

#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>

namespace reebdex {

enum class RequestClass { health, keyed, unauthenticated };

class RequestWorkers {
 public:
  // `workers` threads for keyed and unauthenticated requests, of which unauthenticated ones hold
  // at most `unauthenticated`; at most `queued` keyed requests wait for one of them (each holds
  // its connection's descriptor: an unbounded queue used the descriptors up, and then /health
  // could not connect); `health` threads for /health and /ready.
  RequestWorkers(std::size_t workers, std::size_t unauthenticated, std::size_t queued,
                 std::size_t health);
  ~RequestWorkers() { stop(); }
  RequestWorkers(const RequestWorkers&) = delete;
  RequestWorkers& operator=(const RequestWorkers&) = delete;

  // Runs `job` on a worker of its class (queued while all are busy); false, and `job` not run,
  // when it is unauthenticated and that share is all taken, or keyed and the queue is full.
  bool submit(RequestClass kind, std::function<void()> job);
  // Runs what is queued, then ends the threads.
  void stop();

 private:
  std::unique_ptr<httplib::ThreadPool> workers_, health_;
  const std::size_t unauthenticated_, keyed_;  // requests of each class queued or served at once
  bool stopped_ = false;
  std::shared_ptr<std::atomic<std::size_t>> unauthenticated_held_, keyed_held_;
};

}  // namespace reebdex
