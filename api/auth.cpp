#include "api/auth.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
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

// The digest of a key: of a block of fixed size (the key's bytes, zeros, its length), so that
// hashing a presented key takes the same time whatever its length. A presented key longer than
// any configured one keeps its true length in the block, and so never matches.
std::string key_digest(std::string_view key) {
  std::string block(kMaxKeyBytes + 8, '\0');
  key.copy(block.data(), std::min(key.size(), kMaxKeyBytes));
  std::uint64_t length = key.size();
  for (int i = 0; i < 8; ++i, length >>= 8)
    block[kMaxKeyBytes + std::size_t(i)] = char(length & 0xff);
  return sha256_hex(block);
}

bool digest_matches(const std::string& presented, const std::string& digest) {
  return !digest.empty() && constant_time_equal(presented, digest);
}

}  // namespace

ApiKeys::ApiKeys(std::string_view admin_key, std::string_view search_key) {
  // A key over kMaxKeyBytes (refused by check_key where keys are read) fails closed: its digest
  // is one no presented key has.
  auto digest = [](std::string_view key) {
    return key.size() > kMaxKeyBytes ? std::string("-") : key_digest(key);
  };
  if (!admin_key.empty()) admin_digest_ = digest(admin_key);
  if (!search_key.empty()) search_digest_ = digest(search_key);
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
  // One digest of fixed work, compared with both, whichever matches: timing says nothing about
  // the key's length or which key it is.
  const std::string presented = key_digest(*token);
  const bool admin = digest_matches(presented, admin_digest_);
  const bool search = digest_matches(presented, search_digest_);
  if (access == Access::write) {
    if (admin) return std::nullopt;
    return make_error("forbidden", "this route needs the admin key");
  }
  if (admin || search) return std::nullopt;
  return make_error("forbidden", "the key is not valid for this route");
}

bool ApiKeys::recognises(std::string_view authorization_header) const {
  const std::optional<std::string_view> token = bearer_token(authorization_header);
  if (!token) return false;
  const std::string presented = key_digest(*token);
  const bool admin = digest_matches(presented, admin_digest_);
  const bool search = digest_matches(presented, search_digest_);
  return admin || search;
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
  if (auto problem = check_key(key, "key file " + path)) return *problem;
  return key;
}

Result<std::string> key_from(const std::string& file, const char* variable) {
  if (!file.empty()) return read_key_file(file);
  const char* env = std::getenv(variable);
  if (!env) return std::string();
  const std::string key(trim(env));
  if (auto problem = check_key(key, variable)) return *problem;
  return key;
}

std::optional<Error> check_key(std::string_view key, const std::string& where) {
  if (key.size() > kMaxKeyBytes)
    return make_error("invalid_parameter", where + ": a key may have at most " +
                                               std::to_string(kMaxKeyBytes) + " bytes");
  return std::nullopt;
}

}  // namespace reebdex
