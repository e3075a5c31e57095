#include "api/request_head.h"

#include <algorithm>
#include <array>
#include <functional>

namespace reebdex {
namespace {

constexpr std::string_view kCrlf = "\r\n";

bool is_token_char(unsigned char c) {
  if (c >= '0' && c <= '9') return true;
  if ((c | 0x20) >= 'a' && (c | 0x20) <= 'z') return true;
  return std::string_view("!#$%&'*+-.^_`|~").find(char(c)) != std::string_view::npos;
}

bool is_token(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return is_token_char(c); });
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = char(c + 32);
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool is_digits(std::string_view s) {
  return !s.empty() && s.size() <= 19 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Error bad_request(std::string message) {
  return make_error("bad_request", std::move(message));
}

std::optional<Error> check_target(std::string_view method, std::string_view target) {
  for (unsigned char c : target)
    if (c <= 0x20 || c >= 0x7f)
      return make_error("invalid_path",
                        "the request target may hold only visible ASCII (percent-encode the rest)");
  // A decoded NUL would end the name the system sees ("index.html%00.js" is index.html). Query
  // values are checked by the routes that take them.
  if (target.substr(0, target.find('?')).find("%00") != std::string_view::npos)
    return make_error("invalid_path", "the request path may not contain an encoded NUL (%00)");
  if (target == "*" && method == "OPTIONS") return std::nullopt;
  if (target.front() != '/')
    return bad_request("the request target must be a path starting with '/'");
  return std::nullopt;
}

std::optional<Error> check_request_line(std::string_view line, RequestHead& head,
                                        const HeadLimits& limits) {
  if (line.size() + 2 > limits.max_line)
    return make_error("uri_too_long", "the request line is longer than " +
                                          std::to_string(limits.max_line) + " bytes");
  const std::size_t first = line.find(' ');
  const std::size_t last = line.rfind(' ');
  if (first == std::string_view::npos || first == last || first == 0 || last + 1 == line.size())
    return bad_request("the request line must be METHOD SP TARGET SP HTTP-VERSION");
  const std::string_view method = line.substr(0, first);
  const std::string_view target = line.substr(first + 1, last - first - 1);
  const std::string_view version = line.substr(last + 1);
  if (!is_token(method)) return bad_request("the request method is not a token");
  if (target.empty() || target.find(' ') != std::string_view::npos)
    return bad_request("the request line must be METHOD SP TARGET SP HTTP-VERSION");
  if (version.size() != 8 || !version.starts_with("HTTP/") || version[6] != '.' ||
      version[5] < '0' || version[5] > '9' || version[7] < '0' || version[7] > '9')
    return bad_request("the request line does not end in HTTP/x.y");
  head.method = std::string(method);
  head.target = std::string(target);
  head.version = std::string(version);
  if (version != "HTTP/1.1" && version != "HTTP/1.0")
    return make_error("http_version_not_supported",
                      "only HTTP/1.1 and HTTP/1.0 are served, not " + head.version);
  if (!is_served_method(method))
    return make_error("method_not_allowed",
                      "the method " + head.method + " is not served (methods are case-sensitive)");
  return check_target(method, target);
}

// One header field line into `head.fields`, or why it is refused.
std::optional<Error> add_field(std::string_view line, RequestHead& head, const HeadLimits& limits) {
  if (line.front() == ' ' || line.front() == '\t')
    return bad_request("obsolete line folding (a header line starting with whitespace)");
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) return bad_request("a header line has no ':'");
  const std::string_view name = line.substr(0, colon);
  if (!is_token(name)) return bad_request("a header name must be a token directly followed by ':'");
  const std::string_view value = trim(line.substr(colon + 1));
  // Handed on as "name: value": a line sent as "name:value" grows by a byte.
  if (name.size() + 2 + value.size() + 2 > limits.max_line)
    return make_error("headers_too_large",
                      "a header line is longer than " + std::to_string(limits.max_line) + " bytes");
  for (unsigned char c : value)
    if ((c < 0x20 && c != '\t') || c == 0x7f)
      return bad_request("the header " + std::string(name) + " holds a control character");
  head.fields.emplace_back(std::string(name), std::string(value));
  return std::nullopt;
}

std::vector<std::string> values_of(const RequestHead& head, std::string_view lower_name) {
  std::vector<std::string> out;
  for (const auto& [name, value] : head.fields)
    if (lower(name) == lower_name) out.push_back(value);
  return out;
}

// Transfer-Encoding must be exactly "chunked": RFC 9112 §6.3 makes a request whose final coding
// is not chunked unreadable (400); other codings before it are not implemented here (501).
// Empty list items (", chunked") and a second field are refused too: cpp-httplib compares the
// first field with "chunked" as it is, so any other spelling would be read another way.
std::optional<Error> check_transfer_encoding(const std::vector<std::string>& fields) {
  if (fields.size() > 1) return bad_request("more than one Transfer-Encoding field");
  std::vector<std::string> codings;
  std::string_view rest = fields.front();
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = trim(rest.substr(0, comma));
    if (item.empty()) return bad_request("an empty item in Transfer-Encoding");
    codings.push_back(lower(item));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (codings.empty() || codings.back() != "chunked")
    return bad_request("Transfer-Encoding must end in chunked");
  if (codings.size() > 1) {
    if (std::count(codings.begin(), codings.end(), "chunked") > 1)
      return bad_request("Transfer-Encoding names chunked more than once");
    return make_error("transfer_encoding_unsupported",
                      "only Transfer-Encoding: chunked is supported (compress the body with "
                      "Content-Encoding: gzip instead)");
  }
  return std::nullopt;
}

std::optional<Error> check_framing(RequestHead& head) {
  const auto lengths = values_of(head, "content-length");
  const auto codings = values_of(head, "transfer-encoding");
  for (const std::string& length : lengths)
    if (!is_digits(length)) return bad_request("Content-Length must be a decimal number");
  if (std::adjacent_find(lengths.begin(), lengths.end(), std::not_equal_to<>()) != lengths.end())
    return bad_request("two different Content-Length values");
  if (!lengths.empty() && !codings.empty())
    return bad_request("both Content-Length and Transfer-Encoding: send one of them");
  if (!codings.empty()) {
    if (head.version == "HTTP/1.0")
      return bad_request("Transfer-Encoding is not defined for HTTP/1.0");
    if (auto problem = check_transfer_encoding(codings)) return problem;
    head.chunked = true;
  }
  if (!lengths.empty()) head.content_length = std::stoull(lengths.front());
  // cpp-httplib reads no body for these methods: one would be taken for the next request.
  if ((head.chunked || head.content_length > 0) &&
      (head.method == "GET" || head.method == "HEAD" || head.method == "OPTIONS"))
    return bad_request(head.method + " takes no body");
  return std::nullopt;
}

// Host and Origin decide what a request may do (api/origin_policy.h): one of each at most, and
// no '%' (cpp-httplib percent-decodes field values, so "localhost%00.evil" would read as
// "localhost").
std::optional<Error> check_authority_fields(const RequestHead& head) {
  for (const char* name : {"host", "origin"}) {
    const auto values = values_of(head, name);
    if (values.size() > 1) return bad_request("more than one " + std::string(name) + " field");
    if (!values.empty() && values.front().find_first_of("% \t") != std::string::npos)
      return bad_request("the " + std::string(name) + " field may not hold '%' or blanks");
  }
  if (values_of(head, "host").empty() && head.version == "HTTP/1.1")
    return bad_request("HTTP/1.1 needs a Host");
  return std::nullopt;
}

// What is handed on: fields the daemon does not act on are dropped, and a repeated (equal)
// Content-Length is given once.
std::string forwarded_head(const RequestHead& head) {
  std::string out = head.method + " " + head.target + " " + head.version + "\r\n";
  bool length_given = false;
  for (const auto& [name, value] : head.fields) {
    const std::string key = lower(name);
    if (key == "range" || key == "if-range") continue;
    if (key == "content-length") {
      if (length_given) continue;
      length_given = true;
    }
    if (key == "transfer-encoding") {
      out += "Transfer-Encoding: chunked\r\n";  // as cpp-httplib compares it
      continue;
    }
    out += name + ": " + value + "\r\n";
  }
  return out + "\r\n";
}

}  // namespace

bool is_served_method(std::string_view method) {
  static constexpr std::array<std::string_view, 7> kServed{"GET",   "HEAD",   "POST",   "PUT",
                                                           "PATCH", "DELETE", "OPTIONS"};
  return std::find(kServed.begin(), kServed.end(), method) != kServed.end();
}

std::size_t request_head_end(std::string_view bytes, HeadScan* scan) {
  HeadScan local;
  HeadScan& state = scan ? *scan : local;
  // RFC 9112 §2.2: empty lines before the request line (left over from a previous body) are
  // ignored.
  if (state.leading) {
    while (bytes.substr(state.at).starts_with(kCrlf)) state.at += 2;
    if (bytes.size() - state.at < 2) return std::string_view::npos;  // more may be CRLF
    state.leading = false;
  }
  while (state.at < bytes.size()) {
    const std::size_t newline = bytes.find('\n', state.at);
    if (newline == std::string_view::npos) return std::string_view::npos;
    const std::string_view line = bytes.substr(state.at, newline - state.at);
    state.at = newline + 1;
    if (line.empty() || line == "\r") return state.at;
  }
  return std::string_view::npos;
}

HeadCheck check_request_head(std::string_view bytes, const HeadLimits& limits) {
  HeadCheck check;
  auto refuse = [&check](Error error) {
    check.refusal = std::move(error);
    return check;
  };
  if (bytes.size() > limits.max_bytes)
    return refuse(make_error("headers_too_large", "the request head is larger than " +
                                                      std::to_string(limits.max_bytes) + " bytes"));
  while (bytes.starts_with(kCrlf)) bytes.remove_prefix(2);
  bool first = true;
  std::size_t lines = 0;
  while (!bytes.empty()) {
    const std::size_t newline = bytes.find('\n');
    if (newline == std::string_view::npos || newline == 0 || bytes[newline - 1] != '\r')
      return refuse(bad_request("every line of the request head must end in CRLF"));
    const std::string_view line = bytes.substr(0, newline - 1);
    bytes.remove_prefix(newline + 1);
    if (line.empty()) break;
    if (first) {
      first = false;
      if (auto problem = check_request_line(line, check.head, limits))
        return refuse(std::move(*problem));
      continue;
    }
    if (line.size() + 2 > limits.max_line)
      return refuse(
          make_error("headers_too_large",
                     "a header line is longer than " + std::to_string(limits.max_line) + " bytes"));
    if (++lines > limits.max_fields)
      return refuse(make_error(
          "headers_too_large",
          "the request has more than " + std::to_string(limits.max_fields) + " header fields"));
    if (auto problem = add_field(line, check.head, limits)) return refuse(std::move(*problem));
  }
  if (first) return refuse(bad_request("the request has no request line"));
  if (auto problem = check_framing(check.head)) return refuse(std::move(*problem));
  if (auto problem = check_authority_fields(check.head)) return refuse(std::move(*problem));
  check.head.forwarded = forwarded_head(check.head);
  return check;
}

}  // namespace reebdex
