// The web page's files (built from web/ into a folder, `reebdex serve --web-root`), read for the
// routes GET / and GET /web/{file}: one flat folder, names checked, a Content-Type per extension.
#pragma once

#include <string>

#include "core/base/result.h"

namespace reebdex {

struct WebFile {
  std::string bytes;
  std::string content_type;
};

// `name` is one path segment (no '/', no control byte); names starting with '.' and symbolic
// links are refused, so nothing outside `root` is reached. Fails with "web_page_not_built" when
// `root` has no index.html, and with "web_file_not_found" for any other missing file; messages
// never name `root`.
Result<WebFile> read_web_file(const std::string& root, const std::string& name);

}  // namespace reebdex
