#include "core/reading/assimp_importer_choice.h"

#include <assimp/BaseImporter.h>
#include <assimp/importerdesc.h>

#include <cstring>
#include <vector>

namespace reebdex {
namespace {

// Assimp's own names (aiImporterDesc::mName): the glTF 1 importer claims .gltf and .glb too.
const char* importer_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::gltf:
    case MeshFormat::glb:
      return "glTF2 Importer";
    case MeshFormat::dae:
      return "Collada Importer";
    case MeshFormat::fbx:
      return "Autodesk FBX Importer";
    default:
      return nullptr;
  }
}

}  // namespace

std::optional<Error> keep_only_importer_of(Assimp::Importer& importer, MeshFormat format) {
  const char* wanted = importer_name(format);
  std::vector<Assimp::BaseImporter*> others;
  bool found = false;
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    const aiImporterDesc* info = importer.GetImporterInfo(i);
    if (wanted && info && std::strcmp(info->mName, wanted) == 0)
      found = true;
    else
      others.push_back(importer.GetImporter(i));
  }
  if (!found)
    return make_error("internal_error", std::string("this Assimp has no importer named ") +
                                            (wanted ? wanted : "for the format"));
  // Unregistered, an importer is no longer the Importer's to delete.
  for (Assimp::BaseImporter* other : others) {
    if (importer.UnregisterLoader(other) != aiReturn_SUCCESS)
      return make_error("internal_error", "Assimp kept an importer this read does not use");
    delete other;
  }
  return std::nullopt;
}

}  // namespace reebdex
