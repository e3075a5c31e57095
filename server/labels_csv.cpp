#include "server/labels_csv.h"

#include <cctype>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>

#include "server/csv_text.h"

namespace reebdex {
namespace {

bool same_word(const std::string& text, const std::string& lower_case) {
  if (text.size() != lower_case.size()) return false;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (char(std::tolower(static_cast<unsigned char>(text[i]))) != lower_case[i]) return false;
  return true;
}

bool has_outer_blanks(const std::string& text) {
  const auto blank = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  return !text.empty() && (blank(text.front()) || blank(text.back()));
}

std::string joined(const std::vector<std::string>& fields) {
  std::string row;
  for (const std::string& field : fields) {
    if (!row.empty()) row += ',';
    row += csv_field(field);
  }
  return row;
}

Result<std::string> labels_text(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    return make_error("labels_unreadable",
                      path + " is a folder: --labels takes a labels file (CSV, file,class)");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return make_error("labels_unreadable",
                      "cannot open " + path + ": " + std::generic_category().message(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return make_error("labels_unreadable", "cannot read " + path);
  return text.str();
}

Error malformed(const std::string& path, int line, const std::string& what) {
  return make_error("labels_malformed", path + ":" + std::to_string(line) + ": " + what);
}

// The first row: a header of is_labels_header's, or an error that says what it is instead.
std::optional<Error> header_error(const std::string& path, const std::vector<CsvRow>& rows) {
  if (rows.empty())
    return malformed(path, 1, "the file is empty: expected a header row file,class");
  const CsvRow& first = rows.front();
  if (first.fields.size() == 2 && is_labels_header(first.fields[0], first.fields[1]))
    return std::nullopt;
  const std::string row = joined(first.fields);
  if (!first.fields.empty() && first.fields[0].find('.') != std::string::npos)
    return malformed(path, first.line,
                     "the header is missing: the first row (" + row +
                         ") is data, a file name; the file starts with a row file,class");
  return malformed(path, first.line, "the header (" + row + ") is not file,class or file,label");
}

}  // namespace

bool is_labels_header(const std::string& file_column, const std::string& label_column) {
  return same_word(file_column, "file") &&
         (same_word(label_column, "class") || same_word(label_column, "label"));
}

Result<std::map<std::string, std::string>> read_labels_csv(const std::string& path) {
  auto text = labels_text(path);
  if (!text) return text.error();
  auto rows = parse_csv_rows(*text, path);
  if (!rows) return make_error("labels_malformed", rows.error().message);
  if (auto error = header_error(path, *rows)) return *error;
  std::map<std::string, std::string> labels;
  std::map<std::string, int> line_of;  // file name -> the line it is first on
  for (std::size_t i = 1; i < rows->size(); ++i) {
    const CsvRow& row = (*rows)[i];
    const auto at = [&](const std::string& what) { return malformed(path, row.line, what); };
    if (row.fields.size() != 2)
      return at(std::to_string(row.fields.size()) +
                (row.fields.size() == 1 ? " field" : " fields") +
                ", expected 2 (file,class): " + joined(row.fields));
    const std::string& file = row.fields[0];
    const std::string& label = row.fields[1];
    if (file.empty()) return at("the file name is empty");
    if (label.empty()) return at("the label of " + file + " is empty");
    if (has_outer_blanks(file))
      return at("the file name \"" + file + "\" has blanks at its start or end");
    if (has_outer_blanks(label))
      return at("the label \"" + label + "\" of " + file + " has blanks at its start or end");
    if (const auto first = line_of.find(file); first != line_of.end())
      return at(file + " is listed again (first on line " + std::to_string(first->second) + ")");
    line_of[file] = row.line;
    labels[file] = label;
  }
  return labels;
}

}  // namespace reebdex
