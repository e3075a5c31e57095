#include "api/web_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string_view>

namespace reebdex {
namespace {

std::string content_type_for(const std::filesystem::path& name) {
  const std::string ext = name.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".json" || ext == ".map") return "application/json";
  return "application/octet-stream";
}

// One path segment that names a file of the folder itself: no separator, no leading '.', no NUL
// or other control byte (a NUL would end the name the system sees early).
bool is_plain_name(const std::string& name) {
  return !name.empty() && name.front() != '.' &&
         std::none_of(name.begin(), name.end(), [](unsigned char c) {
           return c == '/' || c == '\\' || c < 0x20 || c == 0x7f;
         });
}

// A regular file of the folder, never through a symbolic link (a link could lead out of it).
std::optional<std::string> read_regular_file(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat info {};
  std::optional<std::string> bytes;
  if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode)) {
    bytes.emplace();
    char chunk[1 << 16];
    ssize_t n;
    while ((n = ::read(fd, chunk, sizeof chunk)) > 0) bytes->append(chunk, std::size_t(n));
    if (n < 0) bytes.reset();
  }
  ::close(fd);
  return bytes;
}

}  // namespace

Result<WebFile> read_web_file(const std::string& root, const std::string& name) {
  const std::filesystem::path dir(root);
  const std::optional<std::string> index =
      root.empty() ? std::nullopt : read_regular_file(dir / "index.html");
  // The message names no server path: the operator knows --web-root, a client need not.
  if (!index)
    return make_error("web_page_not_built",
                      "the web page is not built: the web root has no index.html (run "
                      "scripts/build, which bundles web/ with npm, or give reebdex serve "
                      "--web-root DIR)");
  if (!is_plain_name(name)) return make_error("web_file_not_found", "no such web file");
  std::optional<std::string> bytes = name == "index.html" ? index : read_regular_file(dir / name);
  if (!bytes) return make_error("web_file_not_found", "no web file '" + name + "'");
  return WebFile{std::move(*bytes), content_type_for(name)};
}

}  // namespace reebdex
