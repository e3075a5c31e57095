// The snapshot that readers see, replaced whole by writers. A mutex around a shared_ptr copy
// rather than std::atomic<std::shared_ptr>: the critical section is one pointer copy and a
// reference count, and GCC 12's atomic<shared_ptr> guards its pointer with a lock bit that
// ThreadSanitizer cannot follow (it reports a race in every reader), which would hide real
// races in the code around it.
#pragma once

#include <memory>
#include <mutex>

#include "storage/model_index.h"

namespace reebdex {

class PublishedSnapshot {
 public:
  explicit PublishedSnapshot(std::shared_ptr<const IndexSnapshot> first)
      : current_(std::move(first)) {}

  std::shared_ptr<const IndexSnapshot> load() const;
  // The previous snapshot is released after the lock, so a reader never waits for its
  // destruction (the last holder, writer or reader, frees it).
  void store(std::shared_ptr<const IndexSnapshot> next);

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<const IndexSnapshot> current_;
};

}  // namespace reebdex
