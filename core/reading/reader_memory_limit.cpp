#include "core/reading/reader_memory_limit.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace reebdex {

std::size_t reader_memory_allowance(std::size_t input_bytes) {
  const std::size_t per_byte_cap =
      (kReaderMemoryCap - kReaderMemoryBase) / kReaderMemoryPerInputByte;
  if (input_bytes >= per_byte_cap) return kReaderMemoryCap;
  return kReaderMemoryBase + kReaderMemoryPerInputByte * input_bytes;
}

std::size_t mapped_bytes_now() {
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  if (!statm) return 0;
  unsigned long pages = 0;
  const bool read = std::fscanf(statm, "%lu", &pages) == 1;
  std::fclose(statm);
  const long page = sysconf(_SC_PAGESIZE);
  return read && page > 0 ? std::size_t(pages) * std::size_t(page) : 0;
}

}  // namespace reebdex
