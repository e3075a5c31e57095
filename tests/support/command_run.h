// Running the real `reebdex` executable from a test, as a user would: exit code, stdout, and
// (when asked for) stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace reebdex::testing {

struct CommandRun {
  int exit_code;
  std::string out;
  std::string err;  // only from run_reebdex_with_stderr
};

// `command` is a shell line; its stderr goes where the line says.
inline CommandRun run_shell_line(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[65536];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out, {}};
}

// `arguments` follow the executable name; stderr is discarded.
inline CommandRun run_reebdex(const std::string& arguments) {
  // Appended rather than concatenated: GCC 12 at -O1 warns (-Warray-bounds) about the inlined
  // operator+ chain on a temporary.
  std::string line = REEBDEX_BINARY;
  line += ' ';
  line += arguments;
  line += " 2>/dev/null";
  return run_shell_line(line);
}

// Like run_reebdex, with stderr kept in `err`. With `seconds`, a run that has not ended by then
// is stopped (exit code 124): for lines that must be refused, where a daemon started by mistake
// would otherwise serve until the test's own timeout.
inline CommandRun run_reebdex_with_stderr(const std::string& arguments, int seconds = 0) {
  char path[] = "/tmp/reebdex-stderr-XXXXXX";
  const int fd = mkstemp(path);
  if (fd >= 0) close(fd);
  const std::string limit = seconds > 0 ? "timeout " + std::to_string(seconds) + " " : "";
  CommandRun run =
      run_shell_line(limit + std::string(REEBDEX_BINARY) + " " + arguments + " 2>" + path);
  std::stringstream err;
  err << std::ifstream(path).rdbuf();
  run.err = err.str();
  std::remove(path);
  return run;
}

}  // namespace reebdex::testing
