// What the daemon asks of the reader process (reebdex-reader, reader/main.cpp) and how: the
// command line both ends share, and the reader's exit codes that are not an answer. The reader
// is our own program, but its arguments are parsed strictly anyway: a bad one is a refusal, not
// a guess.
//
// The command line is KEY=VALUE words: the limits (memory_bytes, cpu_seconds), the input's
// length (input_bytes: the reader reads exactly that many bytes from stdin before it parses), the
// daemon's pid (parent: the reader exits if it was orphaned before PR_SET_PDEATHSIG took
// effect), then the task: task=read with format, max_vertices and max_faces, or task=probe with
// probe=NAME (reader/reader_probes.h: the tests' way to exercise the real sandbox).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/result.h"

namespace reebdex {

// Exit codes of the reader that are not an answer (an answer exits 0).
constexpr int kReaderExitUsage = 64;        // its command line is not one it accepts
constexpr int kReaderExitInput = 65;        // stdin ended before input_bytes bytes
constexpr int kReaderExitSandbox = 66;      // a limit or the syscall filter could not be set
constexpr int kReaderExitThrew = 70;        // an exception escaped the parse
constexpr int kReaderExitWriteFailed = 71;  // the answer could not be written
constexpr int kReaderExitOrphaned = 72;     // the daemon was gone before the reader started
constexpr int kReaderExitMemory = 73;       // past its memory limit outside the parse

struct ReaderCommand {
  std::uint64_t memory_bytes = 0;  // RLIMIT_AS; 0: none (AddressSanitizer builds)
  std::uint64_t cpu_seconds = 0;
  std::uint64_t input_bytes = 0;
  std::uint64_t parent = 0;  // the daemon's pid
  std::string task;          // "read" or "probe"
  std::string format;        // task=read: a mesh_format_name of an asset format
  std::uint64_t max_vertices = 0, max_faces = 0;
  std::string probe;  // task=probe
};

// The words after the program's name.
std::vector<std::string> reader_arguments(const ReaderCommand& command);

// Errors: "invalid_parameter" (an unknown key, a bad number, a missing or unknown task).
Result<ReaderCommand> parse_reader_arguments(const std::vector<std::string>& words);

}  // namespace reebdex
