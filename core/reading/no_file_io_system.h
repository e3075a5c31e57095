// The file system Assimp is given: one that opens nothing. Importer::ReadFileFromMemory wraps the
// importer's IOSystem in a MemoryIOSystem that answers only its own magic name (the bytes in
// memory) and passes every other name on; with the default IOSystem, any importer (glTF's
// buffers, OBJ's .mtl, Collada, FBX, the many formats Assimp sniffs when the named one refuses
// the bytes) would open that name on the server. With this one every such Open fails, and the
// defaults that would touch the disk (chdir, mkdir, unlink) are replaced too.
#pragma once

#include <assimp/IOSystem.hpp>

namespace reebdex {

class NoFileIOSystem : public Assimp::IOSystem {
 public:
  using Assimp::IOSystem::Open;
  bool Exists(const char* file) const override;
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override;
  void Close(Assimp::IOStream* stream) override;
  bool ChangeDirectory(const std::string& path) override;
  bool CreateDirectory(const std::string& path) override;
  bool DeleteFile(const std::string& file) override;
};

}  // namespace reebdex
