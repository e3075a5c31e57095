// The routes of the daemon itself and its collections: health, readiness, metrics, the
// collections, the consistent snapshot of the index, and the web page's files.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <filesystem>

#include "api/collection_request.h"
#include "api/model_json.h"
#include "api/route_call.h"
#include "api/route_handlers.h"
#include "api/snapshot_copies.h"
#include "api/url_text.h"
#include "api/web_files.h"

namespace reebdex {

using nlohmann::json;

Result<Reply> health(Call&) {
  return ok({{"status", "ok"}});
}

Result<Reply> ready(Call& call) {
  if (!call.ctx.ready.load())
    return make_error("not_ready", "the index is not loaded, or the daemon is stopping");
  const auto snapshot = call.ctx.index.snapshot();
  std::size_t models = 0;
  for (const auto& c : snapshot->collections) models += c->ids.size();
  return ok(
      {{"status", "ready"}, {"collections", snapshot->collections.size()}, {"models", models}});
}

Result<Reply> metrics(Call& call) {
  call.res.status = 200;
  call.res.set_content(call.ctx.metrics.prometheus(*call.ctx.index.snapshot(), call.ctx.ready),
                       "text/plain; version=0.0.4; charset=utf-8");
  return Reply{200, json(), true};
}

Result<Reply> list_collections(Call& call) {
  auto list = call.ctx.index.collections();
  if (!list) return list.error();
  json out = json::array();
  for (const CollectionInfo& c : *list) out.push_back(collection_to_json(c));
  return ok({{"collections", out}});
}

Result<Reply> create_collection(Call& call) {
  Result<RequestBody> body = call.body();
  if (!body) return body.error();
  Result<CollectionRequest> request = parse_collection_request(body->bytes);
  if (!request) return request.error();
  const std::string& name = request->name;
  auto info = call.ctx.index.create_collection(name);
  if (!info) return info.error();
  call.res.set_header("Location", "/v1/collections/" + percent_encode_segment(name));
  return ok(collection_to_json(*info), 201);
}

Result<Reply> get_collection(Call& call) {
  const std::string name = call.segment(1);
  auto info = call.ctx.index.collection(name);
  if (!info) return info.error();
  json out = collection_to_json(*info);
  std::size_t disks = 0, annuli = 0;
  if (const auto c = call.ctx.index.snapshot()->find(name)) {
    for (const ChartSet& s : c->charts) {
      disks += s.disks.size();
      annuli += s.annuli.size();
    }
  }
  out["charts"] = disks + annuli;
  out["disks"] = disks;
  out["annuli"] = annuli;
  return ok(out);
}

Result<Reply> delete_collection(Call& call) {
  auto done = call.ctx.index.delete_collection(call.segment(1));
  if (!done) return done.error();
  return no_content();
}

namespace {

Result<Reply> send_web_file(Call& call, const std::string& name) {
  Result<WebFile> file = read_web_file(call.ctx.web_root, name);
  if (!file) return file.error();
  call.res.status = 200;
  call.res.set_header("Cache-Control", "no-cache");
  set_uncompressed_content(call.res, std::move(file->bytes), file->content_type.c_str());
  return Reply{200, json(), true};
}

}  // namespace

Result<Reply> web_page(Call& call) {
  return send_web_file(call, "index.html");
}

Result<Reply> web_file(Call& call) {
  return send_web_file(call, call.segment(1));
}

namespace {

// A file descriptor closed with the last copy of the content provider that reads it.
struct OpenFile {
  int fd = -1;
  ~OpenFile() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

Result<Reply> snapshot(Call& call) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path copy = snapshot_copy_path(call.ctx.db_path, counter.fetch_add(1));
  std::error_code ignored;
  std::filesystem::remove(copy, ignored);
  auto written = call.ctx.index.write_copy(copy.string());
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

}  // namespace reebdex
