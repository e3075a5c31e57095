// Labels files: CSV with a header line and rows "file,class" (the TOSCA sets' format).
#pragma once

#include <map>
#include <string>

#include "core/base/result.h"

namespace reebdex {

// file name -> class label. Fails with "labels_unreadable" or "labels_malformed" (line named).
Result<std::map<std::string, std::string>> read_labels_csv(const std::string& path);

}  // namespace reebdex
