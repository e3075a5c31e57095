// libFuzzer target: the contained asset reader (Assimp in a child process) on arbitrary bytes.
// The first byte picks the format (glTF, GLB, 3MF, Collada, FBX), the rest is the file. Whatever
// Assimp does in the child, the parent must return a soup that keeps read_mesh's promises or one
// of the documented errors, and stay alive.
#include "fuzz/mesh_reader_target.h"

// In the reader's child there is no RLIMIT_AS under AddressSanitizer: a huge allocation fails
// (Assimp sees bad_alloc) instead of reaching libFuzzer's malloc limit, whose report would come
// from the child.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:max_allocation_size_mb=1536";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using reebdex::MeshFormat;
  if (size == 0) return 0;
  static constexpr MeshFormat kFormats[] = {MeshFormat::gltf, MeshFormat::glb, MeshFormat::threemf,
                                            MeshFormat::dae, MeshFormat::fbx};
  return reebdex::fuzz_mesh_reader(data + 1, size - 1, kFormats[data[0] % 5]);
}
