// API keys (docs/api.md, Keys and access): an admin key for writes and a search key for reads, sent
// as `Authorization: Bearer KEY`. Only SHA-256 digests of the keys are kept (of a fixed-size block
// holding the key, so hashing takes the same time for every presented key), and presented keys
// are compared digest to digest in constant time, so neither a key's bytes nor its length leak
// through timing.
//
// Rules, per route access level (api/route_table.h):
//   open   /health, /ready: always allowed.
//   no key configured at all: everything allowed (the daemon then listens on loopback only).
//   read   needs the search key or the admin key, if a search key is configured; otherwise open.
//   write  needs the admin key; without an admin key configured, writes are refused with
//          "forbidden" whatever is sent (a read-only daemon: no key would help).
// No (or a non-Bearer) Authorization header where a key is needed: "unauthorized" (401). A key
// that is not good enough, a search key on a write route included: "forbidden" (403).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "api/route_table.h"
#include "core/base/result.h"

namespace reebdex {

// Configured keys are at most this long (a presented key of any length is hashed in fixed time).
constexpr std::size_t kMaxKeyBytes = 256;

// "invalid_parameter" for a configured key over kMaxKeyBytes; `where` names its source.
std::optional<Error> check_key(std::string_view key, const std::string& where);

class ApiKeys {
 public:
  ApiKeys() = default;
  // Empty strings mean "not configured".
  ApiKeys(std::string_view admin_key, std::string_view search_key);

  bool any() const { return !admin_digest_.empty() || !search_digest_.empty(); }
  bool has_admin() const { return !admin_digest_.empty(); }
  bool has_search() const { return !search_digest_.empty(); }

  // std::nullopt when the request may go on, else the error to answer with.
  std::optional<Error> check(Access access, std::string_view authorization_header) const;
  // Whether the header holds one of the keys (admin or search): what tells a client with a key
  // from one without, for the workers each may hold (api/request_workers.h).
  bool recognises(std::string_view authorization_header) const;

 private:
  std::string admin_digest_, search_digest_;
};

// The token of "Bearer TOKEN" (scheme case-insensitive, surrounding blanks ignored), or nullopt.
std::optional<std::string_view> bearer_token(std::string_view authorization_header);

// Equal bytes, in time that depends only on the sizes.
bool constant_time_equal(std::string_view a, std::string_view b);

// A key file's content without its trailing newline and blanks; an error if it is unreadable or
// empty.
Result<std::string> read_key_file(const std::string& path);
// A key from its file (read_key_file) when one is named, else from the environment variable
// (surrounding blanks ignored); empty when neither is set.
Result<std::string> key_from(const std::string& file, const char* variable);

}  // namespace reebdex
