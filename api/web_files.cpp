#include "api/web_files.h"

#include <filesystem>
#include <fstream>
#include <sstream>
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

}  // namespace

Result<WebFile> read_web_file(const std::string& root, const std::string& name) {
  const std::filesystem::path dir(root);
  std::error_code ignored;
  if (root.empty() || !std::filesystem::is_regular_file(dir / "index.html", ignored))
    return make_error("web_page_not_built",
                      "the web page is not built: no index.html in '" + root +
                          "' (run scripts/build, which bundles web/ with npm, or give "
                          "reebdex serve --web-root DIR)");
  if (name.empty() || name.front() == '.' || name.find('/') != std::string::npos ||
      name.find('\\') != std::string::npos)
    return make_error("web_file_not_found", "no web file '" + name + "'");
  const std::filesystem::path path = dir / name;
  std::ifstream in(path, std::ios::binary);
  if (!std::filesystem::is_regular_file(path, ignored) || !in)
    return make_error("web_file_not_found", "no web file '" + name + "'");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return WebFile{bytes.str(), content_type_for(path)};
}

}  // namespace reebdex
