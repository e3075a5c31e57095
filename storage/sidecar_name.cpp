#include "storage/sidecar_name.h"

#include "storage/model_index.h"

namespace reebdex {

std::string sidecar_stem(const std::string& file_name) {
  if (file_name.size() <= kSidecarStemBytes) return file_name;
  std::string mark(1, '~');
  mark.append(sha256_hex(file_name), 0, 16);
  std::size_t cut = kSidecarStemBytes - mark.size();
  // Never in the middle of a UTF-8 character: the name stays readable text.
  while (cut > 0 && (static_cast<unsigned char>(file_name[cut]) & 0xC0) == 0x80) --cut;
  std::string stem(file_name, 0, cut);
  stem.append(mark);
  return stem;
}

}  // namespace reebdex
