// Minimal parsing of `reebdex SUBCOMMAND [--flag value | --switch | positional]...`.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace reebdex {

class CommandLine {
 public:
  // `switches` are flags without a value; every other --flag takes the next argument.
  CommandLine(int argc, char** argv, int first, std::set<std::string> switches);

  bool has(const std::string& flag) const { return values_.count(flag) || set_.count(flag); }
  std::optional<std::string> value(const std::string& flag) const;
  double number(const std::string& flag, double fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }
  const std::string& problem() const { return problem_; }  // empty when the line parsed

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> set_;
  std::vector<std::string> positional_;
  std::string problem_;
};

}  // namespace reebdex
