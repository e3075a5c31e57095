// No other document named by a Collada file that reaches a reader: every url="..." and
// source="..." attribute (instance_geometry, instance_node, instance_effect, include, input,
// skin, morph) must be a reference inside the file ("#id"). Assimp resolves only those and the
// reader could not open another file anyway (asset_import.cpp gives Assimp a file system that
// opens nothing); this refuses it first, with a reason. Images' <init_from> file names are not
// refused: Assimp keeps them as texture names and opens nothing, and reebdex reads geometry only.
#pragma once

#include <optional>
#include <string_view>

#include "core/base/result.h"

namespace reebdex {

// "mesh_external_reference", naming the attribute and its value.
std::optional<Error> refuse_collada_external_references(std::string_view dae);

}  // namespace reebdex
