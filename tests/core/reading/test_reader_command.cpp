// The reader's command line, both ends: what the daemon writes the reader reads back, and a
// word it does not know is refused rather than guessed at.
#include <gtest/gtest.h>

#include "core/reading/reader_command.h"

namespace reebdex {
namespace {

TEST(ReaderCommand, ARoundTripKeepsEveryField) {
  ReaderCommand read;
  read.memory_bytes = std::uint64_t(3) << 29;
  read.cpu_seconds = 60;
  read.input_bytes = 123456;
  read.parent = 4242;
  read.task = "read";
  read.format = "glb";
  read.max_vertices = 1'000'000;
  read.max_faces = 2'000'000;
  auto back = parse_reader_arguments(reader_arguments(read));
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->memory_bytes, read.memory_bytes);
  EXPECT_EQ(back->cpu_seconds, 60u);
  EXPECT_EQ(back->input_bytes, 123456u);
  EXPECT_EQ(back->parent, 4242u);
  EXPECT_EQ(back->task, "read");
  EXPECT_EQ(back->format, "glb");
  EXPECT_EQ(back->max_vertices, 1'000'000u);
  EXPECT_EQ(back->max_faces, 2'000'000u);

  ReaderCommand probe;
  probe.task = "probe";
  probe.probe = "files";
  auto probed = parse_reader_arguments(reader_arguments(probe));
  ASSERT_TRUE(probed) << probed.error().message;
  EXPECT_EQ(probed->probe, "files");
}

TEST(ReaderCommand, AnythingElseIsRefused) {
  for (const std::vector<std::string>& words :
       std::vector<std::vector<std::string>>{{},
                                             {"task=read"},                       // no format
                                             {"task=probe"},                      // no probe
                                             {"task=write", "format=glb"},        // no such task
                                             {"task=read", "format=glb", "x=1"},  // unknown key
                                             {"task=read", "format=glb", "input_bytes=-1"},
                                             {"task=read", "format=glb", "input_bytes=12x"},
                                             {"task=read", "format=glb", "input_bytes="},
                                             {"task=read", "format=glb", "--probe-sandbox"}}) {
    auto parsed = parse_reader_arguments(words);
    ASSERT_FALSE(parsed) << ::testing::PrintToString(words);
    EXPECT_EQ(parsed.error().code, "invalid_parameter");
  }
}

}  // namespace
}  // namespace reebdex
