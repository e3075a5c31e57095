// Cancelled imports on the real daemon give their memory back: each cancelled import of about
// 48 MB used to keep about 49 MB (the task kept the meshes it never took for as long as its
// report was kept, and the daemon's malloc kept what was freed). After four of them the daemon's
// resident memory is within a margin of what it was after the first.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "support/http_api_fixture.h"

namespace reebdex::testing {
namespace {

std::int64_t resident_mb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  const std::string text((std::istreambuf_iterator<char>(status)), {});
  std::smatch found;
  if (!std::regex_search(text, found, std::regex(R"(VmRSS:\s+(\d+) kB)"))) return -1;
  return std::stoll(found[1].str()) / 1024;
}

class ImportMemory : public HttpApi {};

TEST_F(ImportMemory, CancelledImportsKeepNoneOfTheirMeshes) {
  auto daemon = start();
  auto c = client(*daemon);
  create_collection(*c, "c");
  httplib::MultipartFormDataItems items;
  const std::string bytes = mesh("cat0");
  for (int i = 0; i < 110; ++i)  // 110 x 447 kB: 49 MB, within the default 64 MiB body
    items.push_back({"mesh", bytes, "m" + std::to_string(i) + ".off", "model/off"});
  std::int64_t after_first = 0;
  for (int round = 0; round < 4; ++round) {
    auto r = c->Post("/v1/collections/c/import", bearer(kAdminKey), items);
    ASSERT_TRUE(r && r->status == 202) << (r ? r->body : "no answer");
    auto cancelled = c->Delete(r->get_header_value("Location"), bearer(kAdminKey));
    ASSERT_TRUE(cancelled && cancelled->status == 200);
    ASSERT_EQ(body_json(cancelled)["state"], "cancelled") << cancelled->body;
    if (round == 0) after_first = resident_mb(daemon->pid());
  }
  const std::int64_t after_last = resident_mb(daemon->pid());
  ASSERT_GT(after_first, 0);
  // Three more imports kept would be some 150 MB more.
  EXPECT_LT(after_last - after_first, 40)
      << after_first << " MB after the first, " << after_last << " MB after the fourth";
}

}  // namespace
}  // namespace reebdex::testing
