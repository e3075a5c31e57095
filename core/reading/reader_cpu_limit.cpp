#include "core/reading/reader_cpu_limit.h"

namespace reebdex {

int reader_cpu_seconds(std::size_t input_bytes) {
  const std::size_t extra = (input_bytes + kReaderBytesPerCpuSecond - 1) / kReaderBytesPerCpuSecond;
  if (extra >= std::size_t(kReaderCpuCapSeconds - kReaderCpuBaseSeconds))
    return kReaderCpuCapSeconds;
  return kReaderCpuBaseSeconds + int(extra);
}

}  // namespace reebdex
