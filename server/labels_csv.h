// Labels files: CSV (RFC 4180, server/csv_text.h) of a header row and one row "file,class" a
// mesh, the TOSCA and realworld sets' format. README, "Labels files", gives the rules.
#pragma once

#include <map>
#include <string>

#include "core/base/result.h"

namespace reebdex {

// The headers accepted, in any letter case: `file,class` (the datasets') and `file,label` (the
// name eval's matrix and the daemon give the second column).
bool is_labels_header(const std::string& file_column, const std::string& label_column);

// file name -> class label. Fails with "labels_unreadable" (missing, a folder, unreadable) or
// "labels_malformed", the message "PATH:LINE: what is wrong": CSV that does not parse, a header
// missing or not one of is_labels_header's, a row without exactly two fields, an empty file name
// or label, one with blanks at its start or end, a file listed twice.
Result<std::map<std::string, std::string>> read_labels_csv(const std::string& path);

}  // namespace reebdex
