// The reader process's sandbox, set up in main() before anything is parsed, in this order:
//   1. contain_process: PR_SET_PDEATHSIG (SIGKILL when the daemon dies; then, in case it died
//      before, an orphan exits), the answer moved to descriptor 3 and stdout pointed at stderr
//      (/dev/null: a library that prints cannot garble the answer), and the limits: RLIMIT_AS
//      from the command (not under AddressSanitizer), RLIMIT_CPU, RLIMIT_FSIZE 0 (no file can
//      grow), RLIMIT_NOFILE 4 (no descriptor beyond the four it holds; 16 in sanitizer builds),
//      RLIMIT_CORE 0.
//   2. read_input: exactly the command's input_bytes from stdin.
//   3. install_syscall_filter: a seccomp filter (libseccomp) of the few system calls a parse
//      makes; opening a file or a socket fails with EACCES (libraries then report an error), any
//      other call kills the process with SIGSYS. reader_sandbox.cpp lists them and says why.
// The probes (reader_probes.h) run after the same three steps.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/reading/reader_command.h"

namespace reebdex {

// Where the answer goes once contained.
constexpr int kAnswerDescriptor = 3;

// 0, or the exit code the reader ends with: kReaderExitOrphaned if its parent is not the daemon
// that started it, kReaderExitSandbox if a step failed.
int contain_process(const ReaderCommand& command);

// std::nullopt when stdin ends before `bytes` bytes.
std::optional<std::string> read_input(std::uint64_t bytes);

bool install_syscall_filter();

}  // namespace reebdex
