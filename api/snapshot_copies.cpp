#include "api/snapshot_copies.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <optional>
#include <string_view>

#include "storage/sidecar_name.h"

namespace reebdex {
namespace {

constexpr std::string_view kPrefix = ".reebdex-snapshot-";

std::filesystem::path folder_of(const std::string& db_path) {
  std::filesystem::path dir = std::filesystem::path(db_path).parent_path();
  return dir.empty() ? std::filesystem::path(".") : dir;
}

std::string own_prefix(const std::string& db_path) {
  // Bounded: a long index name must not make the copy's name pass the file system's limit.
  return std::string(kPrefix) + sidecar_stem(std::filesystem::path(db_path).filename().string()) +
         ".";
}

// "PID-N.sqlite3..." with decimal PID and N: the PID, else nullopt.
std::optional<pid_t> writer_of(std::string_view rest) {
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
  if (ec != std::errc() || pid <= 0 || end == rest.data() + rest.size() || *end != '-')
    return std::nullopt;
  rest.remove_prefix(std::size_t(end - rest.data()) + 1);
  const std::size_t digits = rest.find_first_not_of("0123456789");
  if (digits == 0 || digits == std::string_view::npos ||
      !rest.substr(digits).starts_with(".sqlite3"))
    return std::nullopt;
  return pid;
}

bool is_running(pid_t pid) {
  return ::kill(pid, 0) == 0 || errno == EPERM;
}

bool is_stale_copy(std::string_view name, const std::string& own) {
  // This index's: whoever wrote it is gone, since the caller holds the index's lock (a pid says
  // nothing across restarts: in a container the daemon is pid 1 every time).
  if (name.starts_with(own)) return writer_of(name.substr(own.size())).has_value();
  if (!name.starts_with(kPrefix)) return false;
  const auto pid = writer_of(name.substr(kPrefix.size()));
  return pid && *pid != ::getpid() && !is_running(*pid);
}

}  // namespace

std::filesystem::path snapshot_copy_path(const std::string& db_path, unsigned number) {
  return folder_of(db_path) / (own_prefix(db_path) + std::to_string(::getpid()) + "-" +
                               std::to_string(number) + ".sqlite3");
}

std::size_t remove_stale_snapshot_copies(const std::string& db_path) {
  const std::string own = own_prefix(db_path);
  std::size_t removed = 0;
  std::error_code error;
  std::filesystem::directory_iterator entry(folder_of(db_path), error), end;
  for (; !error && entry != end; entry.increment(error)) {
    if (!is_stale_copy(entry->path().filename().string(), own)) continue;
    std::error_code ignored;
    if (std::filesystem::remove(entry->path(), ignored)) ++removed;
  }
  return removed;
}

}  // namespace reebdex
