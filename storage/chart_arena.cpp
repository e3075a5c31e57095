#include "storage/chart_arena.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>

namespace reebdex {
namespace {

// Chunks double from the first to the largest: a collection of a dozen models reserves 64 KiB
// on disk, not 64 MiB (every collection has its own arena), and a million models take a few
// dozen mappings, the last one's unused part small beside them.
constexpr std::size_t kFirstChunkBytes = std::size_t(64) << 10;
constexpr std::size_t kChunkBytes = std::size_t(64) << 20;

std::size_t page_multiple(std::size_t bytes) {
  const auto page = std::size_t(sysconf(_SC_PAGESIZE));
  return (bytes + page - 1) / page * page;
}

// An unlinked file in `directory`: O_TMPFILE where the file system has it, else a named one
// unlinked at once.
int unlinked_file(const std::string& directory, std::string& why) {
  int fd = open(directory.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0) return fd;
  std::string name = (std::filesystem::path(directory) / ".reebdex-charts-XXXXXX").string();
  fd = mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) {
    why = "cannot make a file in " + directory + ": " + std::strerror(errno);
    return -1;
  }
  unlink(name.c_str());
  return fd;
}

// `size` bytes of the file reserved on disk and mapped shared; null, and why, when they cannot be.
char* reserved_mapping(int fd, std::size_t size, const std::string& directory, std::string& why) {
  if (const int e = posix_fallocate(fd, 0, off_t(size)); e != 0) {
    why = "cannot reserve " + std::to_string(size >> 10) + " KiB in " + directory + ": " +
          std::strerror(e);
    return nullptr;
  }
  void* base = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (base == MAP_FAILED) {
    why = std::string("cannot map the charts' file: ") + std::strerror(errno);
    return nullptr;
  }
  return static_cast<char*>(base);
}

}  // namespace

ChartArena::ChartArena(std::string directory)
    : directory_(std::move(directory)), next_chunk_(kFirstChunkBytes) {}

ChartArena::~ChartArena() {
  for (const Chunk& c : chunks_) munmap(c.base, c.size);
}

std::string ChartArena::grow(std::size_t bytes) {
  std::string why;
  const int fd = unlinked_file(directory_, why);
  if (fd < 0) return why;
  const std::size_t size = page_multiple(std::max(bytes, next_chunk_));
  char* base = reserved_mapping(fd, size, directory_, why);
  // The mapping keeps the file: a descriptor held per collection would use up the daemon's
  // (api/http_server.cpp keeps 256 for its own files) with a few hundred collections.
  close(fd);
  if (!base) return why;
  next_chunk_ = std::min(2 * next_chunk_, kChunkBytes);
  // The chunk filled before is complete: its pages leave this process (not the page cache).
  if (!chunks_.empty()) madvise(chunks_.back().base, chunks_.back().size, MADV_DONTNEED);
  chunks_.push_back({base, size});
  used_in_last_ = 0;
  return "";
}

void* ChartArena::do_allocate(std::size_t bytes, std::size_t alignment) {
  std::lock_guard lock(mutex_);
  if (use_.heap_reason.empty()) {
    const auto fits = [&] {
      if (chunks_.empty()) return false;
      const std::size_t at = (used_in_last_ + alignment - 1) / alignment * alignment;
      return at + bytes <= chunks_.back().size;
    };
    std::string why = fits() ? "" : grow(bytes);
    if (why.empty()) {
      used_in_last_ = (used_in_last_ + alignment - 1) / alignment * alignment;
      void* p = chunks_.back().base + used_in_last_;
      used_in_last_ += bytes;
      use_.file_bytes += bytes;
      return p;
    }
    use_.heap_reason = std::move(why);  // and from now on, the heap
  }
  use_.heap_bytes += bytes;
  return std::pmr::new_delete_resource()->allocate(bytes, alignment);
}

bool ChartArena::in_a_chunk(const void* p) const {
  const auto* c = static_cast<const char*>(p);
  for (const Chunk& chunk : chunks_)
    if (c >= chunk.base && c < chunk.base + chunk.size) return true;
  return false;
}

void ChartArena::do_deallocate(void* p, std::size_t bytes, std::size_t alignment) {
  std::lock_guard lock(mutex_);
  // The file's space is given back all at once, with the arena.
  if (use_.heap_reason.empty() || in_a_chunk(p)) return;
  std::pmr::new_delete_resource()->deallocate(p, bytes, alignment);
}

void ChartArena::release_written() {
  std::lock_guard lock(mutex_);
  // Every chunk: what was read since it was filled (the load's summaries read every model) was
  // faulted in again.
  for (const Chunk& c : chunks_) madvise(c.base, c.size, MADV_DONTNEED);
}

ChartArenaUse ChartArena::use() const {
  std::lock_guard lock(mutex_);
  return use_;
}

std::shared_ptr<ChartArena> chart_arena_beside(const std::string& index_path) {
  if (index_path.empty() || index_path == ":memory:") return nullptr;
  std::filesystem::path directory = std::filesystem::path(index_path).parent_path();
  if (directory.empty()) directory = ".";
  return std::make_shared<ChartArena>(directory.string());
}

}  // namespace reebdex
