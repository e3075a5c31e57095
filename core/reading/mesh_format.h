// The mesh file formats reebdex reads, named by file extension or recognised from content.
#pragma once

#include <string_view>

namespace reebdex {

enum class MeshFormat { off, obj, ply, stl, unknown };

// From a file name, a path or a bare extension, case-insensitively: "x/y.OFF", ".off" and "off"
// all give MeshFormat::off; anything else gives MeshFormat::unknown.
MeshFormat mesh_format_from_name(std::string_view file_name_or_extension);

// "off", "obj", "ply", "stl" or "unknown".
const char* mesh_format_name(MeshFormat format);

// Recognises a format from the bytes themselves, for files without a known extension: an
// OFF/COFF/NOFF... header, "ply", a binary STL whose announced triangle count matches the size,
// "solid" followed by "facet", or OBJ "v " lines. MeshFormat::unknown if none fits.
MeshFormat sniff_mesh_format(std::string_view bytes);

}  // namespace reebdex
