#include "api/url_text.h"

#include <cstdint>

#include "storage/name_validation.h"

namespace reebdex {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";

void append_escaped(std::string& out, unsigned char c) {
  out += '%';
  out += kHex[c >> 4];
  out += kHex[c & 15];
}

}  // namespace

std::string percent_encode_segment(std::string_view segment) {
  std::string out;
  for (const char ch : segment) {
    const auto c = static_cast<unsigned char>(ch);
    const bool unreserved = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                            (c >= '0' && c <= '9') || c == '-' || c == '.' || c == '_' || c == '~';
    if (unreserved)
      out += ch;
    else
      append_escaped(out, c);
  }
  return out;
}

bool target_has_encoded_slash(std::string_view target) {
  const std::string_view path = target.substr(0, target.find('?'));
  for (std::size_t i = 0; i + 2 < path.size(); ++i)
    if (path[i] == '%' && path[i + 1] == '2' && (path[i + 2] == 'F' || path[i + 2] == 'f'))
      return true;
  return false;
}

bool valid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = 0;
    std::uint32_t code = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1;
      code = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2;
      code = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3;
      code = c & 0x07;
    } else {
      return false;
    }
    if (i + n >= text.size()) return false;  // the sequence is cut short
    for (std::size_t k = 1; k <= n; ++k) {
      const auto d = static_cast<unsigned char>(text[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      code = (code << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8.
    if ((n == 1 && code < 0x80) || (n == 2 && code < 0x800) || (n == 3 && code < 0x10000) ||
        (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF)
      return false;
    i += n + 1;
  }
  return true;
}

std::optional<std::string> invalid_segment_reason(std::string_view segment, std::string_view what) {
  const std::string name(what);
  if (segment.empty()) return name + " is empty";
  if (segment.find('/') != std::string_view::npos) return name + " cannot contain '/'";
  if (segment == "." || segment == "..")
    return name + " cannot be '.' or '..': URLs resolve those away";
  return std::nullopt;
}

std::optional<std::string> invalid_id_reason(std::string_view id) {
  if (auto reason = invalid_segment_reason(id, "a model id")) return reason;
  if (auto error = check_name(id, "the model id")) return error->message;
  return std::nullopt;
}

std::string printable(std::string_view text, std::size_t max_bytes) {
  std::string out;
  for (const char ch : text.substr(0, max_bytes)) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x21 || c >= 0x7F)
      append_escaped(out, c);
    else
      out += ch;
  }
  if (text.size() > max_bytes) out += "...";
  return out;
}

std::string target_for_log(std::string_view target) {
  const std::size_t query = target.find('?');
  if (query == std::string_view::npos) return std::string(target);
  return std::string(target.substr(0, query)) + "?...";
}

}  // namespace reebdex
