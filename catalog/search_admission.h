// The searches a daemon runs at once and the threads their rankings share (docs/api.md, Searches
// at once). Each search fanning out to every core made 8 clients share 2 cores 16 threads deep;
// instead a search takes a place (first come first served, at most `running` at once, at most
// `queued` waiting: past that it is refused with "overloaded" at once rather than queued without
// end), and its ranking takes its share of the thread budget when it starts: the budget divided
// by the searches holding a place then, at least one. A search alone ranks with them all.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "core/base/result.h"

namespace reebdex {

struct SearchLimits {
  int threads = 0;  // shared by the rankings running: 0 = the machine's cores
  int running = 0;  // searches (analysis and ranking) at once: 0 = the machine's cores
  int queued = 64;  // waiting for a place; past that "overloaded"
};

class SearchAdmission {
 public:
  // A place held from admission to destruction (or until moved from).
  class Place {
   public:
    Place(Place&& other) noexcept : admission_(other.admission_) { other.admission_ = nullptr; }
    Place& operator=(Place&&) = delete;
    Place(const Place&) = delete;
    ~Place();
    // This search's share of the thread budget now: call when its ranking starts.
    int threads() const;

   private:
    friend class SearchAdmission;
    explicit Place(SearchAdmission* admission) : admission_(admission) {}
    SearchAdmission* admission_;
  };

  // A place, once its turn comes, under `limits` (read at each call: they are the catalog's
  // options, set before serving); "overloaded" when `limits.queued` searches wait already.
  Result<Place> enter(const SearchLimits& limits);

  int running() const;
  int waiting() const;

 private:
  void leave();
  int share() const;

  mutable std::mutex mutex_;
  std::condition_variable turn_;
  std::uint64_t next_ticket_ = 0, admitted_ = 0;
  int running_ = 0, threads_ = 1;
};

// The machine's cores, at least one: what a limit of 0 means.
int machine_cores();

}  // namespace reebdex
