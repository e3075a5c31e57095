#include "storage/executable_build_id.h"

#include <elf.h>
#include <link.h>

#include <cstdio>
#include <cstring>

namespace reebdex {
namespace {

// The first object dl_iterate_phdr reports is the executable itself.
int read_build_id(dl_phdr_info* info, std::size_t, void* out) {
  auto& hex = *static_cast<std::string*>(out);
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& header = info->dlpi_phdr[i];
    if (header.p_type != PT_NOTE) continue;
    const char* at = reinterpret_cast<const char*>(info->dlpi_addr + header.p_vaddr);
    const char* end = at + header.p_memsz;
    while (end - at >= std::ptrdiff_t(sizeof(ElfW(Nhdr)))) {
      ElfW(Nhdr) note;
      std::memcpy(&note, at, sizeof note);
      const char* name = at + sizeof note;
      const char* desc = name + ((note.n_namesz + 3) & ~3u);
      if (note.n_type == NT_GNU_BUILD_ID && note.n_namesz == 4 &&
          std::memcmp(name, "GNU", 4) == 0) {
        for (std::uint32_t k = 0; k < note.n_descsz; ++k) {
          char byte[3];
          std::snprintf(byte, sizeof byte, "%02x", unsigned(static_cast<unsigned char>(desc[k])));
          hex += byte;
        }
        return 1;
      }
      at = desc + ((note.n_descsz + 3) & ~3u);
    }
  }
  return 1;
}

}  // namespace

std::string executable_build_id() {
  std::string hex;
  dl_iterate_phdr(read_build_id, &hex);
  return hex;
}

}  // namespace reebdex
