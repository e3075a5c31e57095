// libFuzzer target: arbitrary bytes as every JSON request body the API parses. Today that is
// POST /v1/collections ({"name": ...}), parsed by parse_collection_request and then checked by
// storage's check_name, as the route does. A new JSON body gets its parser called here too.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "api/collection_request.h"
#include "fuzz/fuzz_contract.h"
#include "storage/name_validation.h"

namespace reebdex {
namespace {

void fuzz_collection_request(std::string_view body) {
  const Result<CollectionRequest> request = parse_collection_request(body);
  if (!request) {
    fuzz_require(is_one_of(request.error().code, {"invalid_json", "invalid_name"}),
                 "parse_collection_request fails only with its documented codes");
    return;
  }
  fuzz_require(request->name.find('/') == std::string::npos, "a parsed name holds no '/'");
  if (const auto refused = check_name(request->name, "collection name"))
    fuzz_require(refused->code == "invalid_name", "check_name fails only with invalid_name");
}

}  // namespace
}  // namespace reebdex

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  reebdex::fuzz_collection_request(body);
  return 0;
}
