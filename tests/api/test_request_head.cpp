// The request head as the daemon judges it before cpp-httplib reads it (issue 10, items 3, 4 and
// 7): its bounds, unambiguous body framing, methods and versions served, NUL in paths, and the
// Range fields taken out of what is handed on.
#include <gtest/gtest.h>

#include <string>

#include "api/request_head.h"

namespace reebdex {
namespace {

std::string head(const std::string& request_line, const std::string& fields = "Host: h\r\n") {
  return request_line + "\r\n" + fields + "\r\n";
}

std::string refusal(const std::string& bytes, const HeadLimits& limits = {}) {
  const HeadCheck check = check_request_head(bytes, limits);
  return check.refusal ? check.refusal->code : "ok";
}

TEST(RequestHead, EndIsTheFirstBlankLine) {
  EXPECT_EQ(request_head_end("GET / HTTP/1.1\r\nHost: h\r\n\r\nbody"), 27u);
  EXPECT_EQ(request_head_end("GET / HTTP/1.1\r\nHost: h\r\n"), std::string::npos);
  EXPECT_EQ(request_head_end(""), std::string::npos);
  // Empty lines before the request line (left after a body) are skipped, not an end.
  EXPECT_EQ(request_head_end("\r\n\r\nGET / HTTP/1.1\r\n\r\n"), 22u);
  // A bare LF blank line ends it too, so that such a head is refused rather than waited for.
  EXPECT_EQ(request_head_end("GET / HTTP/1.1\nHost: h\n\n"), 24u);
  EXPECT_EQ(refusal("GET / HTTP/1.1\nHost: h\n\n"), "bad_request");
}

// A head that arrives a byte at a time is searched piece by piece, and ends where a single search
// of the whole would end it, leading empty lines included.
TEST(RequestHead, EndFoundPieceByPieceAsInOneSearch) {
  for (const std::string& whole :
       {std::string("GET / HTTP/1.1\r\nHost: h\r\n\r\nbody"),
        std::string("\r\n\r\nGET / HTTP/1.1\r\n\r\n"), std::string("\r\n"),
        std::string("\r\nGET / HTTP/1.1\nHost: h\n\nX")}) {
    HeadScan scan;
    std::size_t end = std::string::npos;
    std::size_t length = 0;
    while (end == std::string::npos && length < whole.size())
      end = request_head_end(std::string_view(whole).substr(0, ++length), &scan);
    EXPECT_EQ(end, request_head_end(whole)) << whole;
  }
}

TEST(RequestHead, AnOrdinaryRequestIsHandedOnAsSent) {
  const HeadCheck check = check_request_head(
      head("POST /v1/signatures?format=off HTTP/1.1", "Host: h\r\nContent-Length:  12 \r\n"));
  ASSERT_FALSE(check.refusal) << check.refusal->message;
  EXPECT_EQ(check.head.method, "POST");
  EXPECT_EQ(check.head.target, "/v1/signatures?format=off");
  EXPECT_EQ(check.head.forwarded,
            "POST /v1/signatures?format=off HTTP/1.1\r\nHost: h\r\nContent-Length: 12\r\n\r\n");
}

// Item 4: bounded field count and head size, whatever the fields are.
TEST(RequestHead, TooManyFieldsOrBytesAre431) {
  std::string fields = "Host: h\r\n";
  for (int i = 0; i < 99; ++i) fields += "X-" + std::to_string(i) + ": v\r\n";
  EXPECT_EQ(refusal(head("GET / HTTP/1.1", fields)), "ok");  // 100 fields
  EXPECT_EQ(refusal(head("GET / HTTP/1.1", fields + "X-last: v\r\n")), "headers_too_large");
  HeadLimits small;
  small.max_bytes = 64;
  EXPECT_EQ(
      refusal(head("GET / HTTP/1.1", "Host: h\r\nCookie: " + std::string(40, 'c') + "\r\n"), small),
      "headers_too_large");
}

// Item 3: the daemon never answers ranges; Range and If-Range are not handed on.
TEST(RequestHead, RangeFieldsAreDropped) {
  const HeadCheck check = check_request_head(head(
      "GET /m HTTP/1.1", "Host: h\r\nRange: bytes=0-,0-,0-\r\nIf-Range: x\r\nrange: bytes=1-\r\n"));
  ASSERT_FALSE(check.refusal);
  EXPECT_EQ(check.head.forwarded, "GET /m HTTP/1.1\r\nHost: h\r\n\r\n");
}

// Item 7: a body framed two ways is refused, never read the way one side of a proxy reads it.
TEST(RequestHead, AmbiguousBodyFramingIs400) {
  const std::string line = "POST /v1/signatures HTTP/1.1";
  EXPECT_EQ(refusal(head(line, "Host: h\r\nContent-Length: 5\r\nContent-Length: 6\r\n")),
            "bad_request");
  EXPECT_EQ(refusal(head(line, "Host: h\r\nContent-Length: 5\r\nTransfer-Encoding: chunked\r\n")),
            "bad_request");
  EXPECT_EQ(refusal(head(line, "Host: h\r\nContent-Length: 5, 5\r\n")), "bad_request");
  EXPECT_EQ(refusal(head(line, "Host: h\r\nContent-Length: +5\r\n")), "bad_request");
  EXPECT_EQ(refusal(head(line, "Host: h\r\nTransfer-Encoding: chunked, gzip\r\n")), "bad_request");
  EXPECT_EQ(refusal(head(line,
                         "Host: h\r\nTransfer-Encoding: chunked\r\nTransfer-Encoding: "
                         "chunked\r\n")),
            "bad_request");
  EXPECT_EQ(refusal(head("POST / HTTP/1.0", "Transfer-Encoding: chunked\r\n")), "bad_request");
  // Equal repeated lengths are one length, handed on once.
  const HeadCheck same =
      check_request_head(head(line, "Host: h\r\nContent-Length: 5\r\nContent-Length: 5\r\n"));
  ASSERT_FALSE(same.refusal);
  EXPECT_EQ(same.head.forwarded, line + "\r\nHost: h\r\nContent-Length: 5\r\n\r\n");
  EXPECT_EQ(refusal(head(line, "Host: h\r\nTransfer-Encoding:  Chunked \r\n")), "ok");
}

// Item 7: "gzip, chunked" used to hang: cpp-httplib waited for a framing that never came.
TEST(RequestHead, CodingsOtherThanChunkedAre501) {
  EXPECT_EQ(refusal(head("POST / HTTP/1.1", "Host: h\r\nTransfer-Encoding: gzip, chunked\r\n")),
            "transfer_encoding_unsupported");
  // Two fields are refused whatever they say (cpp-httplib would look at the first only).
  EXPECT_EQ(refusal(head("POST / HTTP/1.1",
                         "Host: h\r\nTransfer-Encoding: gzip\r\nTransfer-Encoding: chunked\r\n")),
            "bad_request");
}

// Item 7: TRACE and a lower-case "get" were 400 "malformed"; they are methods not served.
TEST(RequestHead, MethodsAndVersions) {
  for (const char* method : {"GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS"})
    EXPECT_EQ(refusal(head(std::string(method) + " / HTTP/1.1")), "ok") << method;
  for (const char* method : {"TRACE", "CONNECT", "get", "Post", "PROPFIND", "BREW"})
    EXPECT_EQ(refusal(head(std::string(method) + " /health HTTP/1.1")), "method_not_allowed")
        << method;
  EXPECT_EQ(refusal(head("G@T / HTTP/1.1")), "bad_request");
  EXPECT_EQ(refusal(head("GET / HTTP/2.0")), "http_version_not_supported");
  EXPECT_EQ(refusal(head("GET / HTTP/1.0", "")), "ok");  // 1.0 needs no Host
  EXPECT_EQ(refusal(head("GET / HTTP/1.1", "")), "bad_request");
  EXPECT_EQ(refusal(head("GET / HTTP/1.1", "Host: a\r\nHost: b\r\n")), "bad_request");
  EXPECT_EQ(refusal(head("GET / HTTPS/1.1")), "bad_request");
  EXPECT_EQ(refusal(head("GET  / HTTP/1.1")), "bad_request");
  EXPECT_EQ(refusal(head("GET /")), "bad_request");
}

// Item 7: "/web/index.html%00.js" served index.html.
TEST(RequestHead, TargetsMustBeVisibleAsciiWithoutNulInThePath) {
  EXPECT_EQ(refusal(head("GET /web/index.html%00.js HTTP/1.1")), "invalid_path");
  EXPECT_EQ(refusal(head("GET /a?id=x%00y HTTP/1.1")), "ok");  // query values: the route checks
  EXPECT_EQ(refusal(head("GET /caf\xc3\xa9 HTTP/1.1")), "invalid_path");
  EXPECT_EQ(refusal(head("GET /a\x7f HTTP/1.1")), "invalid_path");
  EXPECT_EQ(refusal(head("GET http://h/ HTTP/1.1")), "bad_request");
  EXPECT_EQ(refusal(head("OPTIONS * HTTP/1.1")), "ok");
  // The whole request line counts, as cpp-httplib counts it: a target of 8,192 bytes used to
  // pass here and get cpp-httplib's own 414, its body then read as the next request.
  HeadLimits limits;
  limits.max_line = 32;
  EXPECT_EQ(refusal(head("GET /" + std::string(17, 'a') + " HTTP/1.1"), limits), "uri_too_long");
  EXPECT_EQ(refusal(head("GET /" + std::string(16, 'a') + " HTTP/1.1"), limits), "ok");
  EXPECT_EQ(refusal(head("GET /" + std::string(8180, 'a') + " HTTP/1.1")), "uri_too_long");
}

// Review of issue 10: a field line longer than cpp-httplib takes is refused here, not there.
TEST(RequestHead, LongFieldLinesAre431) {
  EXPECT_EQ(
      refusal(head("GET / HTTP/1.1", "Host: h\r\nX-Long: " + std::string(8190, 'v') + "\r\n")),
      "headers_too_large");
  EXPECT_EQ(
      refusal(head("GET / HTTP/1.1", "Host: h\r\nX-Long: " + std::string(8000, 'v') + "\r\n")),
      "ok");
  // 8,192 bytes as sent, 8,193 as handed on ("X:v" becomes "X: v"): refused here too.
  EXPECT_EQ(refusal(head("GET / HTTP/1.1", "Host: h\r\nX:" + std::string(8188, 'v') + "\r\n")),
            "headers_too_large");
}

// Review of issue 10: cpp-httplib reads no body on GET, HEAD or OPTIONS, so a body there would
// be served as the next request on the connection.
TEST(RequestHead, BodiesOnGetHeadOrOptionsAre400) {
  for (const char* method : {"GET", "HEAD", "OPTIONS"}) {
    EXPECT_EQ(
        refusal(head(std::string(method) + " / HTTP/1.1", "Host: h\r\nContent-Length: 5\r\n")),
        "bad_request")
        << method;
    EXPECT_EQ(refusal(head(std::string(method) + " / HTTP/1.1",
                           "Host: h\r\nTransfer-Encoding: chunked\r\n")),
              "bad_request")
        << method;
    EXPECT_EQ(
        refusal(head(std::string(method) + " / HTTP/1.1", "Host: h\r\nContent-Length: 0\r\n")),
        "ok")
        << method;
  }
  const HeadCheck post =
      check_request_head(head("POST / HTTP/1.1", "Host: h\r\nContent-Length: 42\r\n"));
  EXPECT_EQ(post.head.content_length, 42u);
  EXPECT_FALSE(post.head.chunked);
  const HeadCheck chunked =
      check_request_head(head("PUT / HTTP/1.1", "Host: h\r\ntransfer-encoding: CHUNKED\r\n"));
  ASSERT_FALSE(chunked.refusal);
  EXPECT_TRUE(chunked.head.chunked);
  // Handed on as cpp-httplib compares it.
  EXPECT_EQ(chunked.head.forwarded,
            "PUT / HTTP/1.1\r\nHost: h\r\nTransfer-Encoding: chunked\r\n\r\n");
}

// Review of issue 10: empty items let "chunked," pass here while cpp-httplib, comparing the
// field with "chunked", read the body to the end of the connection.
TEST(RequestHead, TransferEncodingListsHaveNoEmptyItems) {
  for (const char* value : {"chunked,", ", chunked", "chunked, ", ","})
    EXPECT_EQ(refusal(head("POST / HTTP/1.1",
                           "Host: h\r\nTransfer-Encoding: " + std::string(value) + "\r\n")),
              "bad_request")
        << value;
  EXPECT_EQ(refusal(head("POST / HTTP/1.1",
                         "Host: h\r\nTransfer-Encoding: ,\r\nTransfer-Encoding: chunked\r\n")),
            "bad_request");
}

// Review of issue 10: cpp-httplib percent-decodes field values, so "localhost%00.evil" would be
// judged one way by the Host rule and mean another; and which of two Origins would count?
TEST(RequestHead, HostAndOriginAreSingleAndLiteral) {
  EXPECT_EQ(refusal(head("GET / HTTP/1.1", "Host: localhost%00.evil\r\n")), "bad_request");
  EXPECT_EQ(refusal(head("GET / HTTP/1.1", "Host: h\r\nOrigin: http://127.0.0.1%3a8080\r\n")),
            "bad_request");
  EXPECT_EQ(refusal(head("GET / HTTP/1.1", "Host: h\r\nOrigin: http://a\r\nOrigin: http://b\r\n")),
            "bad_request");
  EXPECT_EQ(refusal(head("GET / HTTP/1.1", "Host: [::1]:8080\r\nOrigin: http://[::1]:8080\r\n")),
            "ok");
}

TEST(RequestHead, MalformedFieldsAre400) {
  const std::string line = "GET / HTTP/1.1";
  EXPECT_EQ(refusal(head(line, "Host: h\r\n folded\r\n")), "bad_request");
  EXPECT_EQ(refusal(head(line, "Host: h\r\nX-A : v\r\n")), "bad_request");
  EXPECT_EQ(refusal(head(line, "Host: h\r\nno colon\r\n")), "bad_request");
  EXPECT_EQ(refusal(head(line, "Host: h\r\n: v\r\n")), "bad_request");
  EXPECT_EQ(refusal(head(line, std::string("Host: h\r\nX-A: a\0b\r\n", 19))), "bad_request");
  EXPECT_EQ(refusal(head(line, "Host: h\r\nX-A: caf\xc3\xa9\r\n")), "ok");  // obs-text
  EXPECT_EQ(refusal(head(line, "Host: h\r\nX-A: a\rb\r\n")), "bad_request");
  EXPECT_EQ(refusal("\r\n\r\n"), "bad_request");
}

}  // namespace
}  // namespace reebdex
