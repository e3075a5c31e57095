#include "core/reading/ply_header.h"

#include <optional>
#include <utility>

#include "core/reading/mesh_readers.h"
#include "core/reading/text_scanner.h"

namespace reebdex {
namespace {

std::optional<PlyType> type_from_name(std::string_view name) {
  struct Named {
    std::string_view name;
    PlyType type;
  };
  static constexpr Named kTypes[] = {
      {"char", PlyType::int8},      {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},    {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16},  {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},    {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32},  {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const Named& named : kTypes)
    if (named.name == name) return named.type;
  return std::nullopt;
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank_char(line[i])) ++i;
    std::size_t begin = i;
    while (i < line.size() && !is_blank_char(line[i])) ++i;
    if (i > begin) words.push_back(line.substr(begin, i - begin));
  }
  return words;
}

class HeaderParser {
 public:
  explicit HeaderParser(std::string_view bytes) : bytes_(bytes) {}

  Result<PlyHeader> parse() {
    std::string_view line;
    if (!next_line(line) || line != "ply") return parse_error(1, "a PLY file starts with \"ply\"");
    while (next_line(line)) {
      std::vector<std::string_view> words = split_words(line);
      if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
      if (words[0] == "end_header") {
        header_.data_start = pos_;
        header_.data_line = line_ + 1;
        return std::move(header_);
      }
      std::optional<Error> error;
      if (words[0] == "format") {
        error = parse_format(words);
      } else if (words[0] == "element") {
        error = parse_element(words);
      } else if (words[0] == "property") {
        error = parse_property(words);
      } else {
        error = parse_error(line_, "unknown PLY header line " + quote_token(line));
      }
      if (error) return *error;
    }
    return truncated_error("the PLY header has no end_header");
  }

 private:
  // The next header line without its line end; false at the end of the bytes.
  bool next_line(std::string_view& line) {
    if (pos_ >= bytes_.size()) return false;
    std::size_t end = bytes_.find('\n', pos_);
    if (end == std::string_view::npos) return false;  // a header line always ends
    line = bytes_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    return true;
  }

  std::optional<Error> parse_format(const std::vector<std::string_view>& words) {
    if (words.size() >= 2 && words[1] == "ascii") {
      header_.encoding = PlyEncoding::ascii;
    } else if (words.size() >= 2 && words[1] == "binary_little_endian") {
      header_.encoding = PlyEncoding::binary_little_endian;
    } else if (words.size() >= 2 && words[1] == "binary_big_endian") {
      header_.encoding = PlyEncoding::binary_big_endian;
    } else {
      return parse_error(line_,
                         "unknown PLY format " + quote_token(words.size() >= 2 ? words[1] : ""));
    }
    return std::nullopt;
  }

  std::optional<Error> parse_element(const std::vector<std::string_view>& words) {
    std::int64_t count = 0;
    if (words.size() != 3 || !parse_int(words[2], count) || count < 0)
      return parse_error(line_, "expected \"element <name> <count>\"");
    // The caps and the reading apply to one vertex and one face element.
    if (words[1] == "vertex" || words[1] == "face")
      for (const PlyElement& earlier : header_.elements)
        if (earlier.name == words[1])
          return parse_error(line_, "more than one \"" + std::string(words[1]) + "\" element");
    header_.elements.push_back(
        PlyElement{std::string(words[1]), static_cast<std::uint64_t>(count), {}});
    return std::nullopt;
  }

  std::optional<Error> parse_property(const std::vector<std::string_view>& words) {
    if (header_.elements.empty()) return parse_error(line_, "a PLY property before any element");
    PlyProperty property;
    bool list = words.size() == 5 && words[1] == "list";
    if (!list && words.size() != 3)
      return parse_error(line_, "expected \"property <type> <name>\" or a list property");
    std::optional<PlyType> type = type_from_name(words[list ? 3 : 1]);
    std::optional<PlyType> count_type = list ? type_from_name(words[2]) : PlyType::uint8;
    if (!type || !count_type) return parse_error(line_, "unknown PLY property type");
    property.name = std::string(words.back());
    property.type = *type;
    property.is_list = list;
    property.count_type = *count_type;
    header_.elements.back().properties.push_back(std::move(property));
    return std::nullopt;
  }

  std::string_view bytes_;
  std::size_t pos_ = 0;
  int line_ = 0;
  PlyHeader header_;
};

}  // namespace

int PlyElement::find(std::string_view property_name, bool list) const {
  for (std::size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == property_name && properties[i].is_list == list)
      return static_cast<int>(i);
  return -1;
}

std::size_t ply_type_size(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 1;
}

Result<PlyHeader> parse_ply_header(std::string_view bytes) {
  return HeaderParser(bytes).parse();
}

}  // namespace reebdex
