// libFuzzer target: the contained asset reader (Assimp, lib3mf, in the reebdex-reader process,
// built with the same sanitizers, behind its limits and syscall filter) on arbitrary bytes,
// through read_mesh as the daemon reads. The first byte picks the format (glTF, GLB, 3MF,
// Collada, FBX), the rest is the file. Whatever the library does in the reader, this process
// must get a soup that keeps read_mesh's promises or one of the documented errors, and stay
// alive. (Parsing in this process instead would let AddressSanitizer report inside the parse, but
// it reports Debian's Assimp's own faults, contained by the reader: a stack overflow on nested
// ASCII FBX within two minutes of fuzzing, leaks after parse errors.)
//
// REEBDEX_KEEP_READER_CRASHES=DIR saves each input on which the reader crashed into DIR (a crash
// there is contained, so libFuzzer does not save it): real crashers for the containment tests.
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "fuzz/mesh_reader_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace reebdex;
  if (size == 0) return 0;
  static constexpr MeshFormat kFormats[] = {MeshFormat::gltf, MeshFormat::glb, MeshFormat::threemf,
                                            MeshFormat::dae, MeshFormat::fbx};
  const std::string_view bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  ReadOptions options;
  options.max_vertices = 100'000;
  options.max_faces = 200'000;
  const Result<PolygonSoup> soup = read_mesh(bytes, kFormats[data[0] % 5], options);
  if (soup) {
    check_read_soup(*soup, options);
    return 0;
  }
  check_read_error(soup.error());
  const char* keep = std::getenv("REEBDEX_KEEP_READER_CRASHES");
  if (keep && soup.error().code == "mesh_reader_crashed") {
    const std::string whole(reinterpret_cast<const char*>(data), size);
    const std::string path = std::string(keep) + "/crash-" +
                             std::to_string(std::hash<std::string>{}(whole)) + "." +
                             mesh_format_name(kFormats[data[0] % 5]);
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
      std::fwrite(whole.data(), 1, whole.size(), f);
      std::fclose(f);
    }
  }
  return 0;
}
