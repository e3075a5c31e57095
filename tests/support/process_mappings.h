// This process's memory mappings as /proc/self/maps and smaps give them: for tests of where
// memory is (a file's shared mapping or the heap) and how much of it is resident.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace reebdex::testing {

// The line of /proc/self/maps whose range holds `p` ("" when none does).
inline std::string mapping_of(const void* p) {
  std::ifstream maps("/proc/self/maps");
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  for (std::string line; std::getline(maps, line);) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    range >> std::hex >> begin >> dash >> end;
    if (begin <= at && at < end) return line;
  }
  return "";
}

// The kB of the mapping that holds `p` resident in this process (smaps' Rss), -1 for none.
inline long resident_kb_of_mapping(const void* p) {
  std::ifstream smaps("/proc/self/smaps");
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= at && at < end;
    } else if (inside && line.rfind("Rss:", 0) == 0) {
      return std::stol(line.substr(4));
    }
  }
  return -1;
}

// The kB resident in this process of every arena chunk (a deleted file's mapping) in `directory`.
inline long resident_kb_of_arenas_in(const std::string& directory) {
  std::ifstream smaps("/proc/self/smaps");
  bool inside = false;
  long kb = 0;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (range >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = line.find(" " + directory) != std::string::npos &&
               line.find("(deleted)") != std::string::npos;
    } else if (inside && line.rfind("Rss:", 0) == 0) {
      kb += std::stol(line.substr(4));
    }
  }
  return kb;
}

// The size of the mapping that holds `p` (0 when none does).
inline std::size_t mapping_bytes_of(const void* p) {
  std::istringstream range(mapping_of(p));
  std::uintptr_t begin = 0, end = 0;
  char dash = 0;
  range >> std::hex >> begin >> dash >> end;
  return std::size_t(end - begin);
}

}  // namespace reebdex::testing
