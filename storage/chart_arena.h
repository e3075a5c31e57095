// Memory for a loaded collection's chart sets in a file beside the index instead of the heap
// (docs/storage.md, What a resident model costs). The charts and views are most of what a model
// costs, and ranking reads them only for the few models its summary cannot exclude: in a file's
// pages the kernel keeps those that ranking touches and may drop the others, where anonymous memory
// would keep all of them. The files are made already unlinked, so a crash leaves nothing behind;
// they are a copy of what the load read from SQLite and checked, and live as long as the arena.
//
// A bump allocator over chunks, each an unlinked file of its own mapped shared, its descriptor
// closed once mapped (the mapping keeps the file): freeing is a no-op (a loaded collection's
// pages are never modified, only replaced by copies on the heap), and the files are released when
// the last page allocated from them is dropped. Chunks double in size from 64 KiB to 64 MiB. Each
// chunk's blocks are reserved on disk before it is mapped (a write into a page of a file whose
// disk is full would raise SIGBUS); a chunk that cannot be had, for a full disk or an unwritable
// directory, is taken from the heap instead, and so is every allocation after. The pages of
// chunks already filled leave this process as the next one starts: they stay in the page cache
// and are faulted back in when read.
#pragma once

#include <cstddef>
#include <memory>
#include <memory_resource>
#include <mutex>
#include <string>
#include <vector>

namespace reebdex {

struct ChartArenaUse {
  std::size_t file_bytes = 0;  // allocated from the file
  std::size_t heap_bytes = 0;  // allocated from the heap, where the file could not grow
  std::string heap_reason;     // why, for the first such allocation ("" when none)
};

class ChartArena final : public std::pmr::memory_resource {
 public:
  // An arena whose file is in `directory`; nothing is created before the first allocation.
  explicit ChartArena(std::string directory);
  ~ChartArena() override;
  ChartArena(const ChartArena&) = delete;
  ChartArena& operator=(const ChartArena&) = delete;

  // Unmaps the pages written so far from this process (they stay in the file and the page
  // cache): what ModelPages::from_sorted calls as it summarises the pages placed in the arena.
  void release_written();
  ChartArenaUse use() const;

 private:
  struct Chunk {
    char* base = nullptr;
    std::size_t size = 0;
  };
  void* do_allocate(std::size_t bytes, std::size_t alignment) override;
  void do_deallocate(void* p, std::size_t bytes, std::size_t alignment) override;
  bool do_is_equal(const std::pmr::memory_resource& other) const noexcept override {
    return this == &other;
  }
  // A new chunk of at least `bytes` from the file, or a reason it cannot be had.
  std::string grow(std::size_t bytes);
  bool in_a_chunk(const void* p) const;

  std::string directory_;
  mutable std::mutex mutex_;
  std::size_t next_chunk_;  // the size of the next chunk, unless an allocation needs more
  std::vector<Chunk> chunks_;
  std::size_t used_in_last_ = 0;  // bytes handed out from chunks_.back()
  ChartArenaUse use_;
};

// An arena in the directory of the index file at `index_path`; null for an index in memory
// (SQLite's ":memory:" or an empty path), whose chart sets stay on the heap.
std::shared_ptr<ChartArena> chart_arena_beside(const std::string& index_path);

}  // namespace reebdex
