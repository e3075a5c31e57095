#include "server/csv_text.h"

#include <csv.h>

namespace reebdex {
namespace {

// What the parser's callbacks build: the rows so far, and where the text is.
struct CsvRowsBuilt {
  std::vector<CsvRow> rows;
  CsvRow row;                // being read
  bool between_rows = true;  // the next byte that is not a line end starts a row
  int line = 1;              // of the next byte
};

void end_field(void* bytes, std::size_t size, void* built) {
  auto& rows = *static_cast<CsvRowsBuilt*>(built);
  rows.row.fields.push_back(size == 0 ? std::string()
                                      : std::string(static_cast<char*>(bytes), size));
}

void end_row(int /*terminator*/, void* built) {
  auto& rows = *static_cast<CsvRowsBuilt*>(built);
  rows.rows.push_back(std::move(rows.row));
  rows.row = {};
  rows.between_rows = true;
}

// libcsv's parser, freed on every return. Strict: a quote inside an unquoted field, text after a
// closing quote and a quoted field still open at the end are errors; no space function, so that
// blanks are kept rather than trimmed from unquoted fields.
class StrictCsvParser {
 public:
  StrictCsvParser() {
    ok_ = csv_init(&parser_, CSV_STRICT | CSV_STRICT_FINI) == 0;
    if (ok_) csv_set_space_func(&parser_, [](unsigned char) { return 0; });
  }
  ~StrictCsvParser() {
    if (ok_) csv_free(&parser_);
  }
  StrictCsvParser(const StrictCsvParser&) = delete;
  StrictCsvParser& operator=(const StrictCsvParser&) = delete;

  bool ok() const { return ok_; }
  csv_parser* get() { return &parser_; }

 private:
  csv_parser parser_{};
  bool ok_ = false;
};

Error malformed(const std::string& source, int line, const std::string& what) {
  return make_error("csv_malformed", source + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

Result<std::vector<CsvRow>> parse_csv_rows(std::string_view text, const std::string& source) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  StrictCsvParser parser;
  if (!parser.ok()) return make_error("out_of_memory", "cannot start a CSV parser");
  CsvRowsBuilt built;
  char previous = 0;
  // A byte at a time, so that each row's line and an error's are known (libcsv says neither).
  for (const char c : text) {
    const bool line_end = c == '\r' || c == '\n';
    if (built.between_rows && !line_end) {
      built.row.line = built.line;
      built.between_rows = false;
    }
    if (csv_parse(parser.get(), &c, 1, end_field, end_row, &built) != 1) {
      if (csv_error(parser.get()) != CSV_EPARSE)
        return make_error("out_of_memory", source + ": " + csv_strerror(csv_error(parser.get())));
      return malformed(source, built.line,
                       c == '"' ? "a quote inside a field that does not start with one (quote the "
                                  "whole field and double the quotes inside it)"
                                : "text after a field's closing quote");
    }
    if (c == '\r' || (c == '\n' && previous != '\r')) ++built.line;
    previous = c;
  }
  if (csv_fini(parser.get(), end_field, end_row, &built) != 0)
    return malformed(source, built.row.line, "a quoted field is not closed");
  return std::move(built.rows);
}

std::string csv_field(std::string_view field) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(field);
  std::string quoted(csv_write(nullptr, 0, field.data(), field.size()), '\0');
  csv_write(quoted.data(), quoted.size(), field.data(), field.size());
  return quoted;
}

}  // namespace reebdex
