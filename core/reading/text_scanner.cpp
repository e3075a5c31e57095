#include "core/reading/text_scanner.h"

#include <charconv>
#include <cstdlib>
#include <cstring>

namespace reebdex {

void TextScanner::skip_blank_lines() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (is_blank_char(c)) {
      ++pos_;
    } else if (c == comment_ && comment_ != 0) {
      skip_line();
    } else {
      return;
    }
  }
}

std::string_view TextScanner::take_token() {
  std::size_t begin = pos_;
  while (pos_ < text_.size() && !is_blank_char(text_[pos_]) &&
         (comment_ == 0 || text_[pos_] != comment_))
    ++pos_;
  return text_.substr(begin, pos_ - begin);
}

std::string_view TextScanner::next_token() {
  skip_blank_lines();
  return take_token();
}

std::string_view TextScanner::next_token_on_line() {
  if (at_line_end()) return {};
  return take_token();
}

bool TextScanner::at_line_end() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == '\n') return true;
    if (comment_ != 0 && c == comment_) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      return true;
    }
    if (!is_blank_char(c)) return false;
    ++pos_;
  }
  return true;
}

void TextScanner::skip_line() {
  const void* hit = std::memchr(text_.data() + pos_, '\n', text_.size() - pos_);
  if (!hit) {
    pos_ = text_.size();
    return;
  }
  pos_ = static_cast<std::size_t>(static_cast<const char*>(hit) - text_.data()) + 1;
  ++line_;
}

bool parse_double(std::string_view token, double& out) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);  // from_chars rejects '+'
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, out);
  if (ptr != end) return false;
  if (ec == std::errc::result_out_of_range) {
    // Overflow or underflow: strtod gives the right infinity or tiny value.
    if (token.size() > 200) return false;
    std::string copy(token);
    out = std::strtod(copy.c_str(), nullptr);
    return true;
  }
  return ec == std::errc{};
}

bool parse_int(std::string_view token, std::int64_t& out) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  auto [ptr, ec] = std::from_chars(token.data(), end, out);
  return ec == std::errc{} && ptr == end;
}

bool equals_keyword(std::string_view token, std::string_view lower_keyword) {
  if (token.size() != lower_keyword.size()) return false;
  for (std::size_t i = 0; i < token.size(); ++i) {
    char c = token[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != lower_keyword[i]) return false;
  }
  return true;
}

std::string quote_token(std::string_view token) {
  std::string shown(token.substr(0, 40));
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  if (token.size() > 40) shown += "...";
  return "'" + shown + "'";
}

}  // namespace reebdex
