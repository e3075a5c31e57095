#include "api/snapshot_copies.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <optional>
#include <string_view>

namespace reebdex {
namespace {

constexpr std::string_view kPrefix = ".reebdex-snapshot-";

std::filesystem::path folder_of(const std::string& db_path) {
  std::filesystem::path dir = std::filesystem::path(db_path).parent_path();
  return dir.empty() ? std::filesystem::path(".") : dir;
}

// The writer's process id in a copy's file name (".reebdex-snapshot-PID-N.sqlite3[-journal]").
std::optional<pid_t> writer_of(std::string_view name) {
  if (!name.starts_with(kPrefix)) return std::nullopt;
  name.remove_prefix(kPrefix.size());
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), pid);
  if (ec != std::errc() || pid <= 0 || end == name.data() + name.size() || *end != '-')
    return std::nullopt;
  return pid;
}

bool is_running(pid_t pid) {
  return ::kill(pid, 0) == 0 || errno == EPERM;
}

}  // namespace

std::filesystem::path snapshot_copy_path(const std::string& db_path, unsigned number) {
  return folder_of(db_path) / (std::string(kPrefix) + std::to_string(::getpid()) + "-" +
                               std::to_string(number) + ".sqlite3");
}

std::size_t remove_stale_snapshot_copies(const std::string& db_path) {
  std::size_t removed = 0;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder_of(db_path), error)) {
    const auto pid = writer_of(entry.path().filename().string());
    if (!pid || *pid == ::getpid() || is_running(*pid)) continue;
    std::error_code ignored;
    if (std::filesystem::remove(entry.path(), ignored)) ++removed;
  }
  return removed;
}

}  // namespace reebdex
