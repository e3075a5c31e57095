// The reader's memory limit, relative to the bytes it reads: decompression (Draco in glTF, the
// zip of a 3MF, FBX's zlib arrays) and the libraries' own structures grow with the input, but a
// small file must not be able to take the reader's whole limit. Measured on the glTF, GLB,
// Collada and 3MF files of ../shared/datasets/formats (up to 1.2 MB): all read with 24 MiB +
// 4 bytes a byte, two fail with 2 MiB + 1 a byte; the values below leave five times that.
#pragma once

#include <cstddef>

namespace reebdex {

constexpr std::size_t kReaderMemoryBase = std::size_t(128) << 20;  // the libraries, a small scene
constexpr std::size_t kReaderMemoryPerInputByte = 16;
constexpr std::size_t kReaderMemoryCap = std::size_t(3) << 29;  // 1.5 GiB, as before

// What a read of `input_bytes` may allocate on top of what the reader maps when it starts:
// min(kReaderMemoryCap, kReaderMemoryBase + kReaderMemoryPerInputByte * input_bytes).
std::size_t reader_memory_allowance(std::size_t input_bytes);

// The address space this process maps now (/proc/self/statm): the reader's code and libraries,
// which its RLIMIT_AS counts too, so it adds them to the allowance. 0 if it cannot be read.
std::size_t mapped_bytes_now();

}  // namespace reebdex
