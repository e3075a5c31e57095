// Running the parsers that are not trusted with hostile bytes (Assimp, lib3mf) in a process of
// their own: the reader executable (reebdex-reader, reader/main.cpp), started fresh with
// posix_spawn for each read. It shares nothing of the daemon's memory (a fork would: an
// out-of-bounds read in the parser would return the daemon's keys and other requests' meshes),
// holds no descriptor of the daemon's, and sandboxes itself before it parses (limits, a seccomp
// filter: no file system, no network, no new process; reader/reader_sandbox.h). Whatever it does
// (crashes, loops, allocates without end) the caller gets an error value and goes on.
//
// The file's bytes go to the reader's stdin (a socket pair, written with MSG_NOSIGNAL: a reader
// that dies early is no SIGPIPE here); it writes one length-prefixed answer on stdout (a pipe);
// its stderr is /dev/null, every other descriptor closed, its environment empty. The parent polls
// both against the caller's deadline and a wall time limit, refuses an answer longer than its cap
// before allocating it, and always reaps the reader (no zombies).
//
// Error codes: "mesh_reader_crashed" (the reader died by a signal, including its syscall filter's
// SIGSYS, or exited without an answer), "mesh_reader_limit" (its CPU time or wall time limit),
// "analysis_timeout" or "analysis_cancelled" (the caller's deadline), "reader_missing" (no reader
// executable, reader_location.h), "internal_error" (spawn or pipe failed, the reader refused its
// command line or could not set up its sandbox).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/base/analysis_deadline.h"
#include "core/base/result.h"
#include "core/reading/reader_command.h"

namespace reebdex {

struct ChildLimits {
  // What the reader may map on top of what it maps when it starts (its code and libraries): its
  // RLIMIT_AS is the two together (skipped when built with AddressSanitizer, whose shadow memory
  // alone is larger); an allocation past it fails inside the reader.
  std::size_t memory_bytes = std::size_t(3) << 29;  // 1.5 GiB
  // RLIMIT_CPU, then SIGKILL one second later; the wall time limit covers a reader that waits
  // on a lock.
  int cpu_seconds = 60;
  double wall_seconds = 120;
  // The longest answer the parent accepts (checked from the length prefix before reading on).
  std::size_t max_answer_bytes = std::size_t(1) << 30;
};

// Runs the reader on `input` with `command`'s task (its limits, input length and parent are
// filled in here from `limits` and `input`) and returns its answer. `deadline` may be null.
Result<std::string> run_reader(ReaderCommand command, std::string_view input,
                               const ChildLimits& limits, const AnalysisDeadline* deadline);

}  // namespace reebdex
