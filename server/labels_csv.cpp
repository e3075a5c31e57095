#include "server/labels_csv.h"

#include <fstream>

namespace reebdex {

Result<std::map<std::string, std::string>> read_labels_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) return make_error("labels_unreadable", "cannot open " + path);
  std::map<std::string, std::string> labels;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || number == 1) continue;  // header
    const auto comma = line.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == line.size())
      return make_error("labels_malformed",
                        path + ":" + std::to_string(number) + ": expected file,class");
    labels[line.substr(0, comma)] = line.substr(comma + 1);
  }
  return labels;
}

}  // namespace reebdex
