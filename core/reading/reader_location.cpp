#include "core/reading/reader_location.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace reebdex {
namespace {

bool is_executable_file(const std::string& path) {
  struct stat s {};
  return !path.empty() && stat(path.c_str(), &s) == 0 && S_ISREG(s.st_mode) &&
         access(path.c_str(), X_OK) == 0;
}

std::string beside_this_executable() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return (self.parent_path() / kReaderName).string();
}

}  // namespace

Result<std::string> find_reader() {
  std::vector<std::string> tried;
  if (const char* given = std::getenv("REEBDEX_READER"); given && *given) {
    // Named on purpose: the others are not tried, a wrong name is an error rather than a
    // silent fallback to another reader.
    if (is_executable_file(given)) return std::string(given);
    return make_error("reader_missing", std::string("REEBDEX_READER names ") + given +
                                            ", which is not an executable file");
  }
  for (const std::string& path : {beside_this_executable(), std::string(REEBDEX_BUILD_READER)}) {
    if (is_executable_file(path)) return path;
    if (!path.empty()) tried.push_back(path);
  }
  std::string where;
  for (const std::string& path : tried) where += (where.empty() ? "" : ", ") + path;
  return make_error("reader_missing",
                    std::string("the asset formats' reader (") + kReaderName +
                        ") is not installed: looked for it at " + where +
                        " (install it beside the reebdex executable, or set REEBDEX_READER)");
}

}  // namespace reebdex
