// reebdex-reader: the process in which the asset formats (glTF/GLB, 3MF, Collada, FBX) are
// parsed, started fresh by the daemon for each read (core/reading/reader_process.h) so that
// Assimp and lib3mf never run with hostile bytes in the daemon's memory. It contains itself
// (reader_sandbox.h), reads the file from stdin, installs its syscall filter, parses, and writes
// one length-prefixed answer (core/reading/asset_reader.cpp encodes and decodes it).
//
// Not a command for people: its command line is the daemon's (core/reading/reader_command.h).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "core/reading/asset_reader.h"
#include "core/reading/mesh_format.h"
#include "core/reading/reader_command.h"
#include "reader/reader_probes.h"
#include "reader/reader_sandbox.h"

namespace reebdex {
namespace {

bool write_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t written = write(fd, data, n);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) return false;
    data += written;
    n -= std::size_t(written);
  }
  return true;
}

bool write_answer(const std::string& answer) {
  const std::uint64_t length = answer.size();
  return write_all(kAnswerDescriptor, reinterpret_cast<const char*>(&length), sizeof length) &&
         write_all(kAnswerDescriptor, answer.data(), answer.size());
}

// The task's answer, or an exit code.
int run(const ReaderCommand& command) {
  MeshFormat format = MeshFormat::unknown;
  if (command.task == "read") {
    format = mesh_format_from_name(command.format);
    if (!is_asset_format(format)) return kReaderExitUsage;
  }
  if (const int refused = contain_process(command)) return refused;
  const std::optional<std::string> input = read_input(command.input_bytes);
  if (!input) return kReaderExitInput;
  if (!install_syscall_filter()) return kReaderExitSandbox;
  std::string answer;
  if (command.task == "read") {
    answer = asset_answer(*input, format, command.max_vertices, command.max_faces);
  } else if (std::optional<std::string> probed = run_probe(command.probe, *input)) {
    answer = std::move(*probed);
  } else {
    return kReaderExitUsage;
  }
  return write_answer(answer) ? 0 : kReaderExitWriteFailed;
}

}  // namespace
}  // namespace reebdex

int main(int argc, char** argv) {
  using namespace reebdex;
  const std::vector<std::string> words(argv + std::min(argc, 1), argv + argc);
  const Result<ReaderCommand> command = parse_reader_arguments(words);
  if (!command) return kReaderExitUsage;
  int code = 0;
  try {
    code = run(*command);
  } catch (const std::bad_alloc&) {
    code = kReaderExitMemory;
  } catch (...) {
    code = kReaderExitThrew;
  }
  // No destructors of static objects, no atexit handlers: the answer is out, nothing else is
  // of use (and the filter allows exit_group, not every call they might make).
  _exit(code);
}
