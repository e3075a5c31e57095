#include "server/command_line.h"

#include <cstdlib>

namespace reebdex {

CommandLine::CommandLine(int argc, char** argv, int first, std::set<std::string> switches) {
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      positional_.push_back(arg);
      continue;
    }
    const std::string flag = arg.substr(2);
    if (switches.count(flag)) {
      set_.insert(flag);
    } else if (i + 1 < argc) {
      values_[flag] = argv[++i];
    } else {
      problem_ = "option " + arg + " needs a value";
    }
  }
}

std::optional<std::string> CommandLine::value(const std::string& flag) const {
  auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

double CommandLine::number(const std::string& flag, double fallback) const {
  auto v = value(flag);
  if (!v) return fallback;
  char* end = nullptr;
  const double x = std::strtod(v->c_str(), &end);
  return end && *end == 0 ? x : fallback;
}

}  // namespace reebdex
