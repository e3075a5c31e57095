// libFuzzer target: arbitrary bytes read as ASCII and binary STL.
#include "fuzz/mesh_reader_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return reebdex::fuzz_mesh_reader(data, size, reebdex::MeshFormat::stl);
}
