// Running a parser that is not trusted with hostile bytes (Assimp) in a forked child process:
// whatever it does (crashes, loops, allocates without end) the caller gets an error value and
// goes on. The child has its memory and CPU time limited, writes one length-prefixed answer into
// a pipe and _exit()s; the parent polls the pipe against a deadline, refuses an answer longer
// than its cap before allocating it, and always reaps the child (no zombies).
//
// The daemon is multi-threaded: between fork() and _exit() the child runs only `work` (which
// must not wait for locks that another thread of the parent may hold) and async-signal-safe
// calls. glibc's fork() leaves malloc usable in the child.
//
// Error codes: "mesh_reader_crashed" (the child died by a signal or exited without an answer),
// "mesh_reader_limit" (the child used up its CPU time or wall time limit), "analysis_timeout"
// or "analysis_cancelled" (the caller's deadline), "internal_error" (fork or pipe failed).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "core/base/analysis_deadline.h"
#include "core/base/result.h"

namespace reebdex {

struct ChildLimits {
  // RLIMIT_AS of the child (skipped under AddressSanitizer, whose shadow memory alone is
  // larger); an allocation past it fails inside the child.
  std::size_t memory_bytes = std::size_t(3) << 29;  // 1.5 GiB
  // RLIMIT_CPU, then SIGKILL one second later; the wall time limit covers a child that sleeps
  // or waits on a lock.
  int cpu_seconds = 60;
  double wall_seconds = 120;
  // The longest answer the parent accepts (checked from the length prefix before reading on).
  std::size_t max_answer_bytes = std::size_t(1) << 30;
};

// Runs `work` in a child process and returns the string it produced. `work` may throw: the
// child then exits without an answer ("mesh_reader_crashed"). `deadline` may be null.
Result<std::string> run_in_child(const std::function<std::string()>& work,
                                 const ChildLimits& limits, const AnalysisDeadline* deadline);

}  // namespace reebdex
