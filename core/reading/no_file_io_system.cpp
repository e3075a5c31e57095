#include "core/reading/no_file_io_system.h"

#include <assimp/IOStream.hpp>

namespace reebdex {

bool NoFileIOSystem::Exists(const char*) const {
  return false;
}

Assimp::IOStream* NoFileIOSystem::Open(const char*, const char*) {
  return nullptr;
}

// Only streams of ours would come here, and there are none.
void NoFileIOSystem::Close(Assimp::IOStream*) {}

bool NoFileIOSystem::ChangeDirectory(const std::string&) {
  return false;
}

bool NoFileIOSystem::CreateDirectory(const std::string&) {
  return false;
}

bool NoFileIOSystem::DeleteFile(const std::string&) {
  return false;
}

}  // namespace reebdex
