// libFuzzer target: arbitrary bytes read as PLY in all three encodings: ascii,
// binary_little_endian, binary_big_endian.
#include "fuzz/mesh_reader_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return reebdex::fuzz_mesh_reader(data, size, reebdex::MeshFormat::ply);
}
