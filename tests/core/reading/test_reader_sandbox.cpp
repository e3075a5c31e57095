// The reader process's sandbox, exercised in the real reebdex-reader behind its real filter
// (reader/reader_sandbox.h): it is a fresh process holding nothing of the daemon's memory, it
// cannot open a file or a socket, start a process or trace one, and a glTF naming a file of the
// server reads nothing of that file even when no check of ours stands before the reader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/reading/asset_reader.h"
#include "core/reading/reader_process.h"
#include "support/asset_files.h"
#include "support/reader_probe.h"

namespace reebdex {
namespace {

using testing::run_probe;

// A fork of this process would hold this secret in its heap (it copies the parent's memory):
// a reader started with exec must not. The reader is told the secret only masked, and reports
// that it does find the masked copy (its scan sees its heap).
TEST(ReaderSandbox, TheReaderHoldsNothingOfTheDaemonsMemory) {
  std::mt19937 random(28);
  std::string secret(48, '\0');
  for (char& c : secret) c = char(random());
  // On the heap (brk area) of this process: small enough for malloc's main arena.
  std::vector<std::string> copies(64, secret);
  std::string masked = secret;
  for (char& c : masked) c = char(c ^ 0x5A);
  auto answer = run_probe("heap", masked);
  ASSERT_TRUE(answer) << answer.error().message;
  EXPECT_NE(answer->find(" secret=0 "), std::string::npos) << *answer;
  EXPECT_EQ(answer->find(" input=0"), std::string::npos) << *answer;  // the scan works
  EXPECT_EQ(answer->find("heap_bytes=0 "), std::string::npos) << *answer;
}

TEST(ReaderSandbox, TheReaderCannotOpenAFileOrASocket) {
  ASSERT_TRUE(std::filesystem::exists("/etc/hostname"));  // what the probe tries to open
  auto answer = run_probe("files");
  ASSERT_TRUE(answer) << answer.error().message;
  for (const char* call :
       {"open", "openat", "creat", "stat", "socket_inet", "socket_unix", "connect"})
    EXPECT_NE(answer->find(std::string(call) + "=EACCES"), std::string::npos)
        << call << " in " << *answer;
  EXPECT_EQ(answer->find("allowed"), std::string::npos) << *answer;
}

TEST(ReaderSandbox, StartingAProcessTracingOrSignallingKillsTheReader) {
  for (const char* probe : {"exec", "fork", "ptrace", "kill"}) {
    auto answer = run_probe(probe);
    ASSERT_FALSE(answer) << probe << " answered " << *answer;
    EXPECT_EQ(answer.error().code, "mesh_reader_crashed") << probe;
    EXPECT_NE(answer.error().message.find("sandbox"), std::string::npos)
        << probe << ": " << answer.error().message;
  }
}

Result<PolygonSoup> read_in_reader(const std::string& bytes, MeshFormat format) {
  ReaderCommand command;
  command.task = "read";
  command.format = mesh_format_name(format);
  command.max_vertices = 1000;
  command.max_faces = 1000;
  ReadOptions options;
  options.max_vertices = 1000;
  options.max_faces = 1000;
  auto answer = run_reader(command, bytes, {}, nullptr);
  if (!answer) return answer.error();
  return decode_asset_answer(*answer, options, bytes.size());
}

// Sent straight to the reader, past read_asset's checks of the URIs: the buffer named by an
// absolute path, a file: URI or a relative path is a file the reader cannot open.
TEST(ReaderSandbox, AGltfNamingAServerFileReadsNothingOfIt) {
  const testing::GltfScene scene{
      {{{{1.25, 2.5, 3.75}, {4.5, 5.25, 6.125}, {7.0, 8.5, 9.75}}, {0, 1, 2}, 4}}};
  const auto folder =
      std::filesystem::temp_directory_path() / ("reebdex-sandbox-" + std::to_string(getpid()));
  std::filesystem::create_directories(folder);
  const auto server_file = folder / "server.bin";
  std::ofstream(server_file, std::ios::binary) << testing::gltf_parts(scene).buffer;
  // The same scene with its buffer embedded reads: what the reader would return from the file.
  auto embedded = read_in_reader(testing::gltf_text(scene), MeshFormat::gltf);
  ASSERT_TRUE(embedded) << embedded.error().message;
  ASSERT_EQ(embedded->positions.size(), 3u);
  const std::string relative =
      std::filesystem::relative(server_file, std::filesystem::current_path()).string();
  for (const std::string& uri :
       {server_file.string(), "file://" + server_file.string(), relative}) {
    for (MeshFormat format : {MeshFormat::gltf, MeshFormat::glb}) {
      const std::string json = testing::gltf_text(scene, uri);
      const std::string bytes =
          format == MeshFormat::gltf ? json : testing::glb_container(json, "");
      auto soup = read_in_reader(bytes, format);
      EXPECT_FALSE(soup) << uri << " as " << mesh_format_name(format) << " read "
                         << soup->positions.size() << " vertices";
    }
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace reebdex
