// The head of an HTTP/1.x request (request line and header fields), read and judged by the daemon
// itself before cpp-httplib sees it. cpp-httplib 0.11 keeps every header it is sent, takes the
// first of two Content-Lengths, reads a body framed by both Content-Length and Transfer-Encoding,
// waits for a chunked framing that "gzip, chunked" never brings, and answers Range requests with
// partial and multi-part bodies of any count. Here the head is bounded, its framing must be
// unambiguous, and what the daemon does not serve (Range) is taken out of it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

struct HeadLimits {
  std::size_t max_bytes = 32 << 10;  // request line, fields and the blank line
  std::size_t max_fields = 100;
  // The request line and each field line, CRLF included: cpp-httplib's own limits, so that it
  // never refuses on its own a head judged here.
  std::size_t max_line = 8192;
};

struct RequestHead {
  std::string method, target, version;                      // as on the request line
  std::vector<std::pair<std::string, std::string>> fields;  // kept fields, names as sent
  std::string forwarded;  // the head handed on: request line, kept fields, blank line
  // How the body is framed: its Content-Length, or chunked, or neither (no body).
  std::uint64_t content_length = 0;
  bool chunked = false;
};

// A head judged: `head` holds what could be parsed (the request line once it is valid), and
// `refusal` the first defect found, if any.
struct HeadCheck {
  RequestHead head;
  std::optional<Error> refusal;
};

// How far a head arriving in pieces has been searched, so that each piece is scanned once (a
// head sent a byte at a time would otherwise be scanned again from its start for every byte).
struct HeadScan {
  std::size_t at = 0;   // the start of the first line not yet complete
  bool leading = true;  // still in the empty lines before the request line
};

// The offset just past the blank line that ends a head starting at bytes[0], or npos while the
// head has not ended. With `scan`, the search resumes where the last call on the same (grown)
// bytes left it.
std::size_t request_head_end(std::string_view bytes, HeadScan* scan = nullptr);

// Judges a whole head (as request_head_end delimits it). Refusal codes: headers_too_large (431:
// too many fields, too many bytes, a field line over max_line), uri_too_long (414: a request
// line over max_line), bad_request (400: a malformed line, an ambiguous body framing, a body on
// GET, HEAD or OPTIONS, a Host or Origin that is repeated or holds '%'),
// invalid_path (400: a control byte in the target, an encoded NUL in its path), method_not_allowed
// (405: a method the daemon never serves, such as TRACE or a lower-case "get"),
// transfer_encoding_unsupported (501: a transfer coding other than chunked),
// http_version_not_supported (505). Range and If-Range fields are dropped: every answer is the
// whole body.
HeadCheck check_request_head(std::string_view head, const HeadLimits& limits = {});

// The methods the daemon serves at all; any other is refused before routing.
bool is_served_method(std::string_view method);

}  // namespace reebdex
