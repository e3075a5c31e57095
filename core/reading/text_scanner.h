// Tokens of the text mesh formats (OFF, OBJ, ASCII PLY and STL), read in place from one buffer
// with std::from_chars: no iostreams, no per-line copies. Tracks the line number for error
// messages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace reebdex {

class TextScanner {
 public:
  // comment: the character that starts a comment running to the end of the line, or 0 for none.
  TextScanner(std::string_view text, char comment, std::size_t start = 0, int start_line = 1)
      : text_(text), comment_(comment), pos_(start), line_(start_line) {}

  // The next token, crossing line ends and comments; empty at the end of the text.
  std::string_view next_token();
  // The next token on the current line; empty when the line (or the text) ends first.
  std::string_view next_token_on_line();
  // Moves past the end of the current line.
  void skip_line();
  // Skips blanks and comments on the current line; true if nothing else is left on it.
  bool at_line_end();

  int line() const { return line_; }
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return text_.size() - pos_; }
  bool at_end() const { return pos_ >= text_.size(); }

 private:
  void skip_blank_lines();
  std::string_view take_token();

  std::string_view text_;
  char comment_;
  std::size_t pos_;
  int line_;
};

inline bool is_blank_char(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Whole-token conversions; false if the token is not entirely a number. Parsing "nan" and "inf"
// succeeds: non-finite coordinates are reported by validation, with the vertex index.
bool parse_double(std::string_view token, double& out);
bool parse_int(std::string_view token, std::int64_t& out);

// Case-insensitive equality with a lower-case keyword.
bool equals_keyword(std::string_view token, std::string_view lower_keyword);

// Token shortened and quoted for an error message.
std::string quote_token(std::string_view token);

}  // namespace reebdex
