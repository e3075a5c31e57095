// Running the real `reebdex` executable from a test, as a user would: exit code and stdout.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace reebdex::testing {

struct CommandRun {
  int exit_code;
  std::string out;
};

// `arguments` follow the executable name; stderr is discarded.
inline CommandRun run_reebdex(const std::string& arguments) {
  const std::string command = std::string(REEBDEX_BINARY) + " " + arguments + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[65536];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

}  // namespace reebdex::testing
