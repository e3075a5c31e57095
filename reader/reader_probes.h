// The reader's diagnostic tasks (task=probe), for the tests: each runs after the very same
// sandbox as a parse (reader_sandbox.h), so that what the tests see of a probe is what a hostile
// file could do in a parse. The daemon never asks for one. Probes:
//   files     tries open, openat, creat and stat of /etc/hostname, socket (inet and unix) and
//             connect; answers "call=ERRNO_NAME" for each, or "call=allowed"
//   exec, fork, ptrace, kill   tries that call; answers only if it returned (the filter should
//             kill the process with SIGSYS first)
//   heap      the input is a secret XORed with 0x5A; scans the whole heap (brk area) for the
//             secret and for the input itself; answers "heap_bytes=N secret=K input=M"
//   crash     raises SIGSEGV          throw  throws an exception out of the task
//   spin      loops on the CPU        wait   waits for ever on a futex (a lock never released)
//   allocate  allocates the input's decimal number of bytes; answers "allocated" or "bad_alloc"
//   answer    answers the input's decimal number of bytes
//   echo      answers the input
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace reebdex {

// std::nullopt for a probe of another name.
std::optional<std::string> run_probe(std::string_view name, const std::string& input);

}  // namespace reebdex
