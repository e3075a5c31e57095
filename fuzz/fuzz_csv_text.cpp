// libFuzzer target: arbitrary bytes as a labels file's text, parsed by libcsv through
// parse_csv_rows (server/csv_text.h), the only parser of files the command line is given that is
// not a mesh reader. Besides the sanitizers: the only error is csv_malformed, lines only grow,
// and every row parsed, written back with csv_field, parses to the same fields.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/fuzz_contract.h"
#include "server/csv_text.h"

namespace reebdex {
namespace {

void fuzz_csv_text(std::string_view bytes) {
  Result<std::vector<CsvRow>> rows = parse_csv_rows(bytes, "fuzz");
  if (!rows) {
    fuzz_require(rows.error().code == "csv_malformed", "malformed CSV is csv_malformed");
    return;
  }
  int line = 0;
  std::string written;
  for (const CsvRow& row : *rows) {
    fuzz_require(row.line >= line && row.line >= 1, "rows come in line order, from line 1");
    line = row.line;
    std::string text;
    for (std::size_t f = 0; f < row.fields.size(); ++f)
      text += (f ? "," : "") + csv_field(row.fields[f]);
    // A row of one empty field writes as a blank line, which is passed over: nothing to compare.
    if (text.empty()) continue;
    // After a first row: a byte order mark is only dropped at the start of the text.
    Result<std::vector<CsvRow>> again = parse_csv_rows("x\r\n" + text + "\r\n", "again");
    fuzz_require(bool(again) && again->size() == 2 && (*again)[1].fields == row.fields,
                 "a row written with csv_field reads back as the same fields");
  }
}

}  // namespace
}  // namespace reebdex

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  reebdex::fuzz_csv_text(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
