// CSV text as RFC 4180 has it, read strictly and written with quotes where a field needs them,
// both by libcsv (docs/choices.md, Libraries): fields separated by commas, a field that holds a
// comma, a quote, a CR or an LF quoted with its quotes doubled, rows ended by CRLF, LF or a lone
// CR. Blanks are kept as part of a field, blank lines are passed over, and a UTF-8 byte order mark
// at the start is dropped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

struct CsvRow {
  int line = 0;  // the line the row starts on, from 1 (a quoted line end inside it adds one)
  std::vector<std::string> fields;
};

// Every row of `text`. Fails with "csv_malformed", the message "SOURCE:LINE: what is wrong", for
// a quote inside an unquoted field, text after a closing quote, or a quoted field left open.
Result<std::vector<CsvRow>> parse_csv_rows(std::string_view text, const std::string& source);

// `field` as one CSV field: as it is, or in quotes with its quotes doubled when it holds a comma,
// a quote, a CR or an LF.
std::string csv_field(std::string_view field);

}  // namespace reebdex
