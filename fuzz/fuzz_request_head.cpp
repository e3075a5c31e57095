// libFuzzer target: arbitrary bytes as the start of a connection, judged the way the daemon's
// connection loop (api/http_server.cpp) judges each request head before cpp-httplib reads it:
// request_head_end finds the head, check_request_head accepts or refuses it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "api/request_head.h"
#include "fuzz/fuzz_contract.h"

namespace reebdex {
namespace {

bool has_field(std::string_view forwarded, std::string_view lower_name) {
  std::string lowered(forwarded);
  for (char& c : lowered)
    if (c >= 'A' && c <= 'Z') c = char(c + 32);
  return lowered.find("\r\n" + std::string(lower_name) + ":") != std::string::npos;
}

void fuzz_request_head(std::string_view bytes) {
  const HeadLimits limits;
  const std::size_t end = request_head_end(bytes);
  if (end == std::string_view::npos) return;
  fuzz_require(end <= bytes.size(), "the head ends within the bytes");
  const HeadCheck check = check_request_head(bytes.substr(0, end), limits);
  if (check.refusal) {
    fuzz_require(is_one_of(check.refusal->code,
                           {"headers_too_large", "uri_too_long", "bad_request", "invalid_path",
                            "method_not_allowed", "transfer_encoding_unsupported",
                            "http_version_not_supported"}),
                 "check_request_head refuses only with its documented codes");
    fuzz_require(!check.refusal->message.empty(), "a refusal says why");
    return;
  }
  const RequestHead& head = check.head;
  fuzz_require(is_served_method(head.method), "an accepted head has a served method");
  fuzz_require(head.fields.size() <= limits.max_fields, "an accepted head is within the bounds");
  fuzz_require(!has_field(head.forwarded, "range") && !has_field(head.forwarded, "if-range"),
               "no Range field is handed on");
  fuzz_require(request_head_end(head.forwarded) == head.forwarded.size(),
               "the handed-on head is exactly one head");
  // What is handed on is accepted again, unchanged: cpp-httplib reads what was judged.
  const HeadCheck again = check_request_head(head.forwarded, limits);
  fuzz_require(!again.refusal, "the handed-on head is accepted");
  fuzz_require(again.head.forwarded == head.forwarded, "judging is idempotent");
}

}  // namespace
}  // namespace reebdex

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  reebdex::fuzz_request_head(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
