#include "storage/name_validation.h"

#include <cstdint>
#include <string>

namespace reebdex {
namespace {

bool is_control(std::uint32_t code_point) {
  return code_point < 0x20 || (code_point >= 0x7f && code_point <= 0x9f);
}

// Code points that change how the text around them is shown rather than showing themselves:
// bidirectional controls (U+202E turns "gpj.exe" into "exe.jpg"), line and paragraph separators,
// the byte order mark, and the noncharacters (U+FDD0..U+FDEF, U+xFFFE and U+xFFFF).
bool is_invisible_or_noncharacter(std::uint32_t c) {
  const bool bidi = c == 0x061c || c == 0x200e || c == 0x200f || (c >= 0x202a && c <= 0x202e) ||
                    (c >= 0x2066 && c <= 0x2069);
  const bool separator = c == 0x2028 || c == 0x2029;
  const bool noncharacter = (c >= 0xfdd0 && c <= 0xfdef) || (c & 0xfffe) == 0xfffe;
  return bidi || separator || c == 0xfeff || noncharacter;
}

// The code point starting at text[i], advancing i past it; nullopt if malformed.
std::optional<std::uint32_t> next_code_point(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  int continuation = 0;
  std::uint32_t code_point = 0, minimum = 0;
  if (lead < 0x80) {
    code_point = lead;
  } else if ((lead & 0xe0) == 0xc0) {
    continuation = 1, code_point = lead & 0x1f, minimum = 0x80;
  } else if ((lead & 0xf0) == 0xe0) {
    continuation = 2, code_point = lead & 0x0f, minimum = 0x800;
  } else if ((lead & 0xf8) == 0xf0) {
    continuation = 3, code_point = lead & 0x07, minimum = 0x10000;
  } else {
    return std::nullopt;
  }
  if (text.size() - i - 1 < std::size_t(continuation)) return std::nullopt;
  for (int k = 1; k <= continuation; ++k) {
    const unsigned char next = byte(i + std::size_t(k));
    if ((next & 0xc0) != 0x80) return std::nullopt;
    code_point = code_point << 6 | (next & 0x3f);
  }
  const bool overlong = code_point < minimum;
  const bool surrogate = code_point >= 0xd800 && code_point <= 0xdfff;
  if (overlong || surrogate || code_point > 0x10ffff) return std::nullopt;
  i += std::size_t(continuation) + 1;
  return code_point;
}

Error invalid(std::string_view what, const std::string& why) {
  return make_error("invalid_name", std::string(what) + " " + why);
}

}  // namespace

bool is_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();)
    if (!next_code_point(text, i)) return false;
  return true;
}

bool is_printable_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::optional<std::uint32_t> code_point = next_code_point(text, i);
    if (!code_point || is_control(*code_point) || is_invisible_or_noncharacter(*code_point))
      return false;
  }
  return true;
}

namespace {

std::optional<Error> check_length(std::string_view name, std::string_view what) {
  if (name.empty()) return invalid(what, "is empty");
  if (name.size() > kMaxNameBytes)
    return invalid(what, "is " + std::to_string(name.size()) + " bytes long; at most " +
                             std::to_string(kMaxNameBytes) + " are allowed");
  return std::nullopt;
}

}  // namespace

std::optional<Error> check_existing_name(std::string_view name, std::string_view what) {
  if (auto error = check_length(name, what)) return error;
  for (std::size_t i = 0; i < name.size();) {
    const std::optional<std::uint32_t> code_point = next_code_point(name, i);
    if (!code_point || is_control(*code_point))
      return invalid(what, "is not UTF-8 text without control characters");
  }
  return std::nullopt;
}

namespace {

std::optional<Error> check_printable(std::string_view text, std::string_view what) {
  if (auto error = check_length(text, what)) return error;
  if (!is_printable_utf8(text))
    return invalid(what,
                   "is not UTF-8 text without control characters, bidirectional controls, line "
                   "separators, byte order marks or noncharacters");
  return std::nullopt;
}

}  // namespace

std::optional<Error> check_name(std::string_view name, std::string_view what) {
  if (auto error = check_printable(name, what)) return error;
  if (name.find('/') != std::string_view::npos) return invalid(what, "cannot contain '/'");
  if (name == "." || name == "..")
    return invalid(what, "cannot be '.' or '..': URLs resolve those away");
  return std::nullopt;
}

std::optional<Error> check_label(std::string_view label) {
  if (label.empty()) return std::nullopt;
  return check_printable(label, "label");
}

std::optional<Error> check_existing_label(std::string_view label) {
  if (label.empty()) return std::nullopt;
  return check_existing_name(label, "label");
}

}  // namespace reebdex
