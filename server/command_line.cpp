#include "server/command_line.h"

#include <cctype>
#include <cstdlib>

namespace reebdex {

CommandLine::CommandLine(int argc, char** argv, int first, std::set<std::string> switches) {
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    // "--name" or a one-letter "-k"; anything else ("-", "--", "-0.5", a path) is positional.
    const bool long_flag = arg.rfind("--", 0) == 0 && arg.size() > 2;
    const bool short_flag = arg.size() == 2 && arg[0] == '-' && std::isalpha((unsigned char)arg[1]);
    if (!long_flag && !short_flag) {
      positional_.push_back(arg);
      continue;
    }
    const std::string flag = arg.substr(long_flag ? 2 : 1);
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
