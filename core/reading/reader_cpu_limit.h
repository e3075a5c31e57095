// The reader's CPU time limit, relative to the bytes it reads. lib3mf walks a 3MF's component tree
// itself while it reads (recursively, before any count of ours is known), so a 6 kB file of 32
// levels held a reader, and an analysis slot, for the whole former 60 s. Parsing real files takes
// far less than a second a MiB (the largest of ../shared/datasets/formats, 1.2 MB, in well under
// one): the limit is 3 s and 1 s more a MiB, at most 60 s.
#pragma once

#include <cstddef>

namespace reebdex {

constexpr int kReaderCpuBaseSeconds = 3;
constexpr std::size_t kReaderBytesPerCpuSecond = std::size_t(1) << 20;
constexpr int kReaderCpuCapSeconds = 60;

// min(kReaderCpuCapSeconds, kReaderCpuBaseSeconds + ceil(input_bytes / kReaderBytesPerCpuSecond)).
int reader_cpu_seconds(std::size_t input_bytes);

}  // namespace reebdex
