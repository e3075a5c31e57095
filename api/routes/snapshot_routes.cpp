// POST /v1/snapshot: a consistent copy of the whole index file, streamed back.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <filesystem>

#include "api/route_call.h"
#include "api/routes/route_groups.h"
#include "api/snapshot_copies.h"

namespace reebdex {
namespace {

using nlohmann::json;

// A file descriptor closed with the last copy of the content provider that reads it.
struct OpenFile {
  int fd = -1;
  ~OpenFile() {
    if (fd >= 0) ::close(fd);
  }
};

Result<Reply> snapshot(Call& call) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path copy = snapshot_copy_path(call.ctx.db_path, counter.fetch_add(1));
  std::error_code ignored;
  std::filesystem::remove(copy, ignored);
  auto written = call.ctx.catalog.write_copy(copy.string());
  if (!written) {
    std::filesystem::remove(copy, ignored);
    return written.error();
  }
  auto file = std::make_shared<OpenFile>();
  file->fd = ::open(copy.c_str(), O_RDONLY | O_CLOEXEC);
  // Unlinked at once: the open descriptor keeps the data until the response is sent, and
  // nothing is left behind whatever happens to the connection.
  std::filesystem::remove(copy, ignored);
  struct stat info {};
  if (file->fd < 0 || ::fstat(file->fd, &info) != 0)
    return make_error("io_error", "cannot read back the snapshot copy");
  call.res.status = 200;
  call.res.set_header("Content-Disposition", "attachment; filename=\"reebdex-snapshot.sqlite3\"");
  call.res.set_content_provider(
      std::size_t(info.st_size), "application/vnd.sqlite3",
      [file](std::size_t offset, std::size_t length, httplib::DataSink& sink) {
        std::array<char, 1 << 16> buffer;
        const ssize_t n =
            ::pread(file->fd, buffer.data(), std::min(length, buffer.size()), off_t(offset));
        if (n <= 0) return false;
        return sink.write(buffer.data(), std::size_t(n));
      });
  return Reply{200, json(), true};
}

constexpr RouteSpec kSnapshotRoutes[] = {
    {.method = "POST",
     .path = "/v1/snapshot",
     .access = Access::write,
     .handler = snapshot,
     .summary = "a consistent copy of the index file"},
};

}  // namespace

std::span<const RouteSpec> snapshot_routes() {
  return kSnapshotRoutes;
}

}  // namespace reebdex
