// The mesh file formats reebdex reads, named by file extension or recognised from content.
#pragma once

#include <string_view>

namespace reebdex {

// off..stl are read by reebdex's own parsers; gltf..fbx ("asset formats") by Assimp or lib3mf in
// the reader process (asset_reader.h).
enum class MeshFormat { off, obj, ply, stl, gltf, glb, threemf, dae, fbx, unknown };

// From a file name, a path or a bare extension, case-insensitively: "x/y.OFF", ".off" and "off"
// all give MeshFormat::off; anything else gives MeshFormat::unknown.
MeshFormat mesh_format_from_name(std::string_view file_name_or_extension);

// "off", "obj", "ply", "stl", "gltf", "glb", "3mf", "dae", "fbx" or "unknown": stable, stored
// with every model and read back by mesh_format_from_name.
const char* mesh_format_name(MeshFormat format);

// Recognises a format from the bytes themselves, for files without a known extension: an
// OFF/COFF/NOFF... header, "ply", a binary STL whose announced triangle count matches the size,
// "solid" followed by "facet", OBJ "v " lines, the GLB magic "glTF", a JSON object with an
// "asset" member (glTF), a zip holding 3D/3dmodel.model (3MF), "<COLLADA", or an FBX header
// ("Kaydara FBX Binary", "; FBX"). MeshFormat::unknown if none fits.
MeshFormat sniff_mesh_format(std::string_view bytes);

// Whether Assimp or lib3mf reads the format (in the reader process) rather than reebdex's own
// parsers.
bool is_asset_format(MeshFormat format);

}  // namespace reebdex
