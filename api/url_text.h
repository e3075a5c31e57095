// Text checks and encodings at the HTTP edge: path segments, ids, log lines.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace reebdex {

// Percent-encodes everything but RFC 3986's unreserved characters (A-Z a-z 0-9 - . _ ~).
std::string percent_encode_segment(std::string_view segment);

// Whether the path part of a raw request target (before '?') holds %2F or %2f. cpp-httplib
// decodes the path before matching routes, so an encoded '/' would split a segment in two.
bool target_has_encoded_slash(std::string_view target);

// Why a collection name or model id (`what`) cannot be a new one, or nullopt: storage's one rule
// for names (storage/name_validation.h: printable UTF-8, one path segment), asked at the edge so
// that a bad name is refused before a body is read or a mesh analysed; the index's writes check
// it again whichever way the name came.
std::optional<std::string> invalid_segment_reason(std::string_view segment, std::string_view what);
std::optional<std::string> invalid_id_reason(std::string_view id);

// At most max_bytes of text with control and non-ASCII bytes as %XX, for log lines.
std::string printable(std::string_view text, std::size_t max_bytes);

// A request target as log lines show it: the path, and "?..." for a query, whose names and
// values are never written (a client may put a key there).
std::string target_for_log(std::string_view target);

}  // namespace reebdex
