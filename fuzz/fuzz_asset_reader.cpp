// libFuzzer target: what the reader process runs (reader/main.cpp: Assimp or lib3mf through
// import_asset, the answer encoded by asset_answer) on arbitrary bytes, in THIS process, so that
// AddressSanitizer sees a memory error of the parse that the reader's sandbox would only contain;
// then what the daemon makes of the answer (decode_asset_answer, read_mesh's checks of a soup).
// The first byte picks the format (glTF, GLB, 3MF, Collada, FBX), the rest is the file. The
// answer must decode to a soup that keeps read_mesh's promises or to one of the documented
// errors. The process around it (spawn, limits, filter) is tested in tests/core/reading.
#include <cstdlib>
#include <string>

#include "core/reading/asset_reader.h"
#include "core/reading/soup_validation.h"
#include "fuzz/mesh_reader_target.h"

// Without the reader's RLIMIT_AS (none under AddressSanitizer, nor in this process), a huge
// allocation must fail (the library sees bad_alloc, import_asset answers mesh_reader_limit)
// instead of reaching libFuzzer's malloc limit.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:max_allocation_size_mb=1536";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace reebdex;
  if (size == 0) return 0;
  static constexpr MeshFormat kFormats[] = {MeshFormat::gltf, MeshFormat::glb, MeshFormat::threemf,
                                            MeshFormat::dae, MeshFormat::fbx};
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  ReadOptions options;
  options.max_vertices = 100'000;
  options.max_faces = 200'000;
  const std::string answer =
      asset_answer(bytes, kFormats[data[0] % 5], options.max_vertices, options.max_faces);
  Result<PolygonSoup> soup = decode_asset_answer(answer, options);
  if (soup && soup->positions.empty()) return 0;  // read_mesh's mesh_empty
  if (soup) {
    if (auto unsound = validate_soup(*soup, options.max_vertices)) soup = *unsound;
  }
  if (soup)
    check_read_soup(*soup, options);
  else
    check_read_error(soup.error());
  return 0;
}
