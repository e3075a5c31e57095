// libFuzzer target: arbitrary bytes read as text OFF (every [ST][C][N][4][n]OFF header) and OFF
// BINARY.
#include "fuzz/mesh_reader_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return reebdex::fuzz_mesh_reader(data, size, reebdex::MeshFormat::off);
}
