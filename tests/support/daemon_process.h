// `reebdex serve` as a child process for tests: started on a free port with the arguments given,
// its bound port read from stdout, its stderr kept in a file, stopped by a signal.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace reebdex::testing {

inline std::string daemon_read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `reebdex serve ...` as a child process; its stdout is read for the bound port, its stderr
// goes to a file.
class Daemon {
 public:
  Daemon(const std::vector<std::string>& arguments, const std::string& log_path,
         const std::vector<std::string>& extra_env = {})
      : log_path_(log_path) {
    int out[2];
    if (::pipe(out) != 0) throw std::runtime_error("pipe");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    posix_spawn_file_actions_addopen(&actions, 2, log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND,
                                     0644);
    std::vector<std::string> argv_strings = {REEBDEX_BINARY, "serve"};
    argv_strings.insert(argv_strings.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& a : argv_strings) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_strings;
    for (char** e = environ; *e; ++e) {
      const std::string entry = *e;
      if (entry.rfind("REEBDEX_ADMIN_KEY=", 0) != 0 && entry.rfind("REEBDEX_SEARCH_KEY=", 0) != 0)
        env_strings.push_back(entry);
    }
    env_strings.insert(env_strings.end(), extra_env.begin(), extra_env.end());
    std::vector<char*> envp;
    for (auto& e : env_strings) envp.push_back(e.data());
    envp.push_back(nullptr);
    const int rc = posix_spawn(&pid_, REEBDEX_BINARY, &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    out_ = out[0];
    if (rc != 0) {
      pid_ = -1;
      return;
    }
    port_ = read_port();
  }

  ~Daemon() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }

  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  std::string stdout_text() const { return stdout_; }
  std::string log() const { return daemon_read_file(log_path_); }

  // Sends `signal` and waits (up to 30 s) for the exit: its exit code, or -1.
  int stop(int signal = SIGTERM) {
    if (pid_ <= 0) return -1;
    ::kill(pid_, signal);
    return wait_exit(std::chrono::seconds(30));
  }

  // For daemons that are expected to exit on their own (bad arguments).
  int wait_exit(std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (std::chrono::steady_clock::now() < until) {
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }

 private:
  int read_port() {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    static const std::regex kListening(R"(listening on [^\n]*:(\d+)\n)");
    while (std::chrono::steady_clock::now() < until) {
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, 100) <= 0) continue;
      char buffer[256];
      const ssize_t n = ::read(out_, buffer, sizeof buffer);
      if (n <= 0) return 0;  // exited without listening
      stdout_.append(buffer, std::size_t(n));
      std::smatch m;
      if (std::regex_search(stdout_, m, kListening)) return std::stoi(m[1]);
    }
    return 0;
  }

  pid_t pid_ = -1;
  int out_ = -1;
  int port_ = 0;
  std::string stdout_;
  std::string log_path_;
};

}  // namespace reebdex::testing
