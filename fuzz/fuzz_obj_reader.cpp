// libFuzzer target: arbitrary bytes read as Wavefront OBJ: v and f lines, i/j/k corners, negative
// indices.
#include "fuzz/mesh_reader_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return reebdex::fuzz_mesh_reader(data, size, reebdex::MeshFormat::obj);
}
