// README's curl examples, run verbatim (only the port and the path of ../shared adjusted) against
// a live daemon: every one must succeed with a 2xx status. If README and the API drift apart,
// this fails.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/command_run.h"
#include "support/daemon_process.h"

namespace {

namespace fs = std::filesystem;

// Built anew rather than replaced in place: GCC 12 warns (-Wrestrict, a false positive) on
// std::string::replace here.
void replace_all(std::string& s, const std::string& from, const std::string& to) {
  std::string out;
  std::size_t start = 0;
  for (std::size_t at; (at = s.find(from, start)) != std::string::npos; start = at + from.size())
    out += s.substr(start, at - start) + to;
  s = out + s.substr(start);
}

std::vector<std::string> readme_curl_commands() {
  std::ifstream in(std::string(REEBDEX_SOURCE_DIR) + "/README.md");
  std::stringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  const auto section = text.find("With the quick start running");
  const auto begin = text.find("```sh\n", section) + 6;
  const auto end = text.find("```", begin);
  std::string block = text.substr(begin, end - begin);
  replace_all(block, "\\\n", " ");
  std::vector<std::string> commands;
  std::istringstream lines(block);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("curl ", 0) == 0) commands.push_back(line);
  return commands;
}

TEST(ReadmeExamples, EveryCurlExampleSucceeds) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("readme-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  reebdex::testing::Daemon daemon({"--db", (dir / "index.db").string(), "--listen", "127.0.0.1:0"},
                                  (dir / "daemon.log").string());
  ASSERT_GT(daemon.port(), 0);
  const auto commands = readme_curl_commands();
  ASSERT_GE(commands.size(), 23u) << "README lost its examples";
  for (std::string command : commands) {
    replace_all(command, "127.0.0.1:8080", "127.0.0.1:" + std::to_string(daemon.port()));
    replace_all(command, "../shared", std::string(REEBDEX_SHARED_DIR));
    // $tmp is the folder README's block makes for its downloads: this test's own.
    command = "cd " + dir.string() + " && tmp=" + dir.string() +
              " && curl -o /dev/null -w '%{http_code}' " + command.substr(5);
    if (command.find(" -o \"$tmp/") != std::string::npos) replace_all(command, "-o /dev/null ", "");
    FILE* pipe = popen(command.c_str(), "r");
    char status[16] = {0};
    const std::size_t n = fread(status, 1, sizeof status - 1, pipe);
    pclose(pipe);
    const std::string code(status, n);
    EXPECT_EQ(code.substr(0, 1), "2") << command << " -> " << code;
  }
  EXPECT_TRUE(fs::exists(dir / "backup.db"));
  EXPECT_TRUE(fs::exists(dir / "cat0.png"));
  EXPECT_TRUE(fs::exists(dir / "openapi.yaml"));
  EXPECT_EQ(fs::file_size(dir / "cat0-stored.off"),
            fs::file_size(std::string(REEBDEX_SHARED_DIR) + "/datasets/tosca5k/meshes/cat0.off"));
  EXPECT_EQ(daemon.stop(), 0);
  fs::remove_all(dir);
}

}  // namespace
