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

std::optional<std::string> invalid_segment_reason(std::string_view segment, std::string_view what) {
  if (auto error = check_name(segment, what)) return error->message;
  return std::nullopt;
}

std::optional<std::string> invalid_id_reason(std::string_view id) {
  return invalid_segment_reason(id, "the model id");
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
