// The header of a PLY file: its encoding and the elements with their properties, as declared.
// Internal to the PLY reader.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };
enum class PlyEncoding { ascii, binary_little_endian, binary_big_endian };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;  // the item type, for a list
  bool is_list = false;
  PlyType count_type = PlyType::uint8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;

  // Index of the non-list (or list) property with this name, or -1.
  int find(std::string_view property_name, bool list) const;
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t data_start = 0;  // byte offset just past "end_header" and its line end
  int data_line = 1;           // line number of the first data line (ASCII error messages)
};

std::size_t ply_type_size(PlyType type);

// Parses everything up to and including "end_header".
Result<PlyHeader> parse_ply_header(std::string_view bytes);

}  // namespace reebdex
