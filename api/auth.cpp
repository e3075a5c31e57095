#include "api/auth.h"

#include <cctype>
#include <fstream>
#include <sstream>

#include "storage/model_index.h"

namespace reebdex {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool digest_matches(std::string_view token, const std::string& digest) {
  return !digest.empty() && constant_time_equal(sha256_hex(token), digest);
}

}  // namespace

ApiKeys::ApiKeys(std::string_view admin_key, std::string_view search_key) {
  if (!admin_key.empty()) admin_digest_ = sha256_hex(admin_key);
  if (!search_key.empty()) search_digest_ = sha256_hex(search_key);
}

std::optional<Error> ApiKeys::check(Access access, std::string_view authorization_header) const {
  if (access == Access::open || !any()) return std::nullopt;
  if (access == Access::read && !has_search()) return std::nullopt;  // reads are public
  // No key would help: say so rather than ask for one.
  if (access == Access::write && !has_admin())
    return make_error("forbidden", "writes are disabled: no admin key is configured");
  const std::optional<std::string_view> token = bearer_token(authorization_header);
  if (!token)
    return make_error("unauthorized", "this route needs a key: send 'Authorization: Bearer KEY'");
  // Both digests are always compared, whichever matches, so timing says nothing about which.
  const bool admin = digest_matches(*token, admin_digest_);
  const bool search = digest_matches(*token, search_digest_);
  if (access == Access::write) {
    if (admin) return std::nullopt;
    return make_error("forbidden", "this route needs the admin key");
  }
  if (admin || search) return std::nullopt;
  return make_error("forbidden", "the key is not valid for this route");
}

std::optional<std::string_view> bearer_token(std::string_view header) {
  header = trim(header);
  constexpr std::string_view kScheme = "bearer";
  if (header.size() <= kScheme.size()) return std::nullopt;
  for (std::size_t i = 0; i < kScheme.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(header[i])) != kScheme[i]) return std::nullopt;
  if (header[kScheme.size()] != ' ' && header[kScheme.size()] != '\t') return std::nullopt;
  const std::string_view token = trim(header.substr(kScheme.size()));
  if (token.empty()) return std::nullopt;
  return token;
}

bool constant_time_equal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  volatile unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff = diff | static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

Result<std::string> read_key_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error("io_error", "cannot read key file " + path);
  std::ostringstream content;
  content << in.rdbuf();
  const std::string key(trim(content.str()));
  if (key.empty()) return make_error("invalid_parameter", "key file " + path + " is empty");
  return key;
}

}  // namespace reebdex
