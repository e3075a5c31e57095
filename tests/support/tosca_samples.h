// TOSCA meshes as uploaded (their bytes), for tests that index real models. Header-only: the
// shared folder's path is a definition of each test executable.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace reebdex::testing {

struct MeshBytes {
  std::string id, label, bytes;  // id: the file name without extension
};

// datasets/tosca5k/meshes/NAME.off of the shared folder; empty bytes if it is missing.
inline MeshBytes tosca_mesh(const std::string& name, const std::string& label = "") {
  std::ifstream in(std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/" + name + ".off",
                   std::ios::binary);
  std::ostringstream bytes;
  if (in) bytes << in.rdbuf();
  return {name, label, bytes.str()};
}

}  // namespace reebdex::testing
