// The reader executable (reebdex-reader) as the installed daemon needs it: `reebdex serve` will
// not start without it, and a command that reads an asset file without it says why
// ("reader_missing"), while the files reebdex parses itself still read.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/command_run.h"

namespace {

namespace fs = std::filesystem;
using reebdex::testing::CommandRun;
using reebdex::testing::run_shell_line;

const std::string kNoReader = "REEBDEX_READER=/nonexistent/reebdex-reader ";

// `arguments` run by the real executable with the environment prefix `environment`; stderr kept.
CommandRun run_with(const std::string& environment, const std::string& arguments) {
  const std::string err_path =
      (fs::path(::testing::TempDir()) / ("reader-install-" + std::to_string(getpid()))).string();
  CommandRun run = run_shell_line(environment + "timeout 60 " + REEBDEX_BINARY + " " + arguments +
                                  " 2>" + err_path);
  std::stringstream err;
  err << std::ifstream(err_path).rdbuf();
  run.err = err.str();
  std::remove(err_path.c_str());
  return run;
}

TEST(ReaderInstall, ServeRefusesToStartWithoutTheReader) {
  const std::string db =
      (fs::path(::testing::TempDir()) / ("no-reader-" + std::to_string(getpid()) + ".db")).string();
  const CommandRun run = run_with(kNoReader, "serve --db " + db + " --listen 127.0.0.1:0");
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("reebdex-reader"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("/nonexistent/reebdex-reader"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(db)) << "refused before the index was opened";
}

TEST(ReaderInstall, AnAssetFileWithoutTheReaderIsReaderMissing) {
  const fs::path duck = fs::path(REEBDEX_SHARED_DIR) / "datasets" / "formats" / "Duck.glb";
  if (!fs::exists(duck)) GTEST_SKIP() << duck << " is not there";
  const CommandRun missing = run_with(kNoReader, "signature --json " + duck.string());
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE((missing.out + missing.err).find("reader_missing"), std::string::npos)
      << missing.out << missing.err;
  // The same command with the build's reader, found without the variable.
  const CommandRun found = run_with("", "signature --json " + duck.string());
  EXPECT_EQ(found.exit_code, 0) << found.err;
  // An OFF file does not need the reader.
  const fs::path off =
      fs::path(REEBDEX_SHARED_DIR) / "datasets" / "tosca5k" / "meshes" / "horse0.off";
  EXPECT_EQ(run_with(kNoReader, "signature --json " + off.string()).exit_code, 0);
}

}  // namespace
