#include "storage/published_snapshot.h"

namespace reebdex {

std::shared_ptr<const IndexSnapshot> PublishedSnapshot::load() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return current_;
}

void PublishedSnapshot::store(std::shared_ptr<const IndexSnapshot> next) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    current_.swap(next);
  }
  // `next` now holds the previous snapshot and is released here, outside the lock.
}

}  // namespace reebdex
