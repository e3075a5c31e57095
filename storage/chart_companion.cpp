#include "storage/chart_companion.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>

#include "storage/chart_arena.h"
#include "storage/chart_set_record.h"
#include "storage/executable_build_id.h"
#include "storage/schema_migrations.h"
#include "storage/sidecar_name.h"

namespace reebdex {
namespace {

// The file: these 8 bytes and the format, a framed header record (the index generation, the
// schema version and the build id of the reebdex that wrote it, the collection count), then per
// collection a framed header record (uid, settings generation, models, damaged, the section's
// length) and its framed records: models (id, label, payload, chart set), then damaged models
// (id, why). A frame is the record's length and its CRC-32.
constexpr char kMagic[8] = {'R', 'B', 'X', 'C', 'H', 'A', 'R', 'T'};
constexpr std::uint32_t kFormat = 1;
constexpr std::size_t kMarkBytes = sizeof kMagic + 4;
constexpr std::size_t kReleasedEvery = std::size_t(64) << 20;

Error stale(const std::string& why) {
  return make_error("companion_stale", why);
}

// Writes records, each framed, through stdio's buffer; the first failure is kept.
class FramedWriter {
 public:
  explicit FramedWriter(std::FILE* file) : file_(file) {}
  void write(const std::string& record) {
    put(frame_of(record).data(), kFrameBytes);
    put(record.data(), record.size());
  }
  void put(const void* bytes, std::size_t n) {
    if (ok_ && std::fwrite(bytes, 1, n, file_) != n) ok_ = false;
    written_ += n;
  }
  bool ok() const { return ok_; }
  std::size_t written() const { return written_; }

 private:
  std::FILE* file_;
  bool ok_ = true;
  std::size_t written_ = 0;
};

std::string collection_header(const CollectionSnapshot& c, std::uint64_t section_bytes) {
  std::string record;
  append_text(record, c.uid);
  append_value(record, c.settings_generation);
  append_value(record, std::uint64_t(c.models.size()));
  append_value(record, std::uint64_t(c.damaged.size()));
  append_value(record, section_bytes);
  return record;
}

// The charts file a load placed the collection's chart sets in; null when none did (an index in
// memory, charts on the heap). Pages that writes made are on the heap, their siblings still in it.
ChartArena* arena_of(const CollectionSnapshot& c) {
  for (const auto& page : c.models.pages())
    if (page->arena) return page->arena.get();
  return nullptr;
}

// One collection's section: its header (the length patched in once known), then its records.
bool write_collection(std::FILE* file, FramedWriter& out, const CollectionSnapshot& c,
                      const std::atomic<bool>& stop) {
  const long header_at = std::ftell(file);
  out.write(collection_header(c, 0));
  const std::size_t begin = out.written();
  std::string record;
  ChartArena* arena = arena_of(c);
  for (std::size_t m = 0; m < c.models.size(); ++m) {
    if (m % 4096 == 0 && stop.load(std::memory_order_relaxed)) return false;
    // Reading every chart set maps the charts files back into the process: let them go again.
    if (arena && m % 65536 == 65535) arena->release_written();
    record.clear();
    append_text(record, c.models.id(m));
    append_text(record, c.models.label(m));
    const SharedPayload& payload = c.models.payload(m);
    append_value(record, std::uint8_t(payload ? 1 : 0));
    append_text(record, payload ? payload->json : std::string());
    append_chart_set(record, c.models.charts(m));
    out.write(record);
  }
  for (const DamagedModel& d : c.damaged) {
    record.clear();
    append_text(record, d.id);
    append_text(record, d.reason);
    out.write(record);
  }
  if (arena) arena->release_written();
  const std::size_t bytes = out.written() - begin;
  if (!out.ok() || std::fseek(file, header_at, SEEK_SET) != 0) return false;
  FramedWriter patch(file);
  patch.write(collection_header(c, bytes));
  return patch.ok() && std::fseek(file, 0, SEEK_END) == 0;
}

// About what the companion of `snapshot` takes (its charts files' bytes, or 5 KB a model on the
// heap), and "io_error" when the disk has not twice that free: the index and its charts files
// need the rest.
std::optional<Error> lacks_room(const IndexSnapshot& snapshot, const std::string& path) {
  std::uintmax_t needed = 0;
  for (const auto& c : snapshot.collections) {
    const ChartArena* arena = arena_of(*c);
    const std::size_t placed = arena ? arena->use().file_bytes : 0;
    needed += std::max<std::uintmax_t>(placed, std::uintmax_t(c->models.size()) * 5000);
  }
  std::error_code error;
  std::filesystem::path directory = std::filesystem::path(path).parent_path();
  const std::filesystem::space_info space =
      std::filesystem::space(directory.empty() ? "." : directory, error);
  if (error || space.available >= 2 * needed) return std::nullopt;
  return make_error("io_error",
                    "not enough room beside the index: " + std::to_string(space.available >> 20) +
                        " MiB free, " + std::to_string(needed >> 20) + " MiB needed twice over");
}

bool synced(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  const bool ok = fd >= 0 && ::fsync(fd) == 0;
  if (fd >= 0) ::close(fd);
  return ok;
}

// A model's record: id, label, payload and chart set.
bool read_model(RecordReader& in, CompanionCollection& out, std::pmr::memory_resource* resource) {
  std::string id, label, payload;
  std::uint8_t has_payload = 0;
  if (!in.get_text(id) || !in.get_text(label) || !in.get(has_payload) || !in.get_text(payload))
    return false;
  SharedPayload parsed;
  if (has_payload) {
    Result<SharedPayload> p = parse_payload(payload);
    if (!p) return false;
    parsed = std::move(*p);
  }
  ChartSet set = placed_in(ChartSet{}, resource);
  if (!in.get_chart_set(set) || !in.at_end()) return false;
  out.ids.push_back(std::move(id));
  out.labels.push_back(std::move(label));
  out.payloads.push_back(std::move(parsed));
  out.charts.push_back(std::move(set));
  return true;
}

}  // namespace

std::string chart_companion_path(const std::string& index_path) {
  if (index_path.empty() || index_path == ":memory:") return "";
  const std::filesystem::path index(index_path);
  return (index.parent_path() / (sidecar_stem(index.filename().string()) + ".reebdex-charts"))
      .string();
}

ChartCompanion::ChartCompanion(ChartCompanion&& other) noexcept
    : path_(std::move(other.path_)),
      base_(std::exchange(other.base_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      sections_(std::move(other.sections_)) {}

ChartCompanion::~ChartCompanion() {
  if (base_) munmap(const_cast<char*>(base_), size_);
}

Result<ChartCompanion> ChartCompanion::open(const std::string& path, std::int64_t generation) {
  // Never a FIFO (an open that would wait forever) or a link (a file named elsewhere).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return stale("there is none (" + std::string(std::strerror(errno)) + ")");
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || std::size_t(st.st_size) < kMarkBytes) {
    ::close(fd);
    return stale("it is not a companion of format " + std::to_string(kFormat));
  }
  const auto size = std::size_t(st.st_size);
  void* mapped = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (mapped == MAP_FAILED) return stale(std::string("cannot map it: ") + std::strerror(errno));
  madvise(mapped, size, MADV_SEQUENTIAL);
  ChartCompanion companion(path, static_cast<const char*>(mapped), size);
  const char* base = companion.base_;
  std::uint32_t format = 0;
  std::memcpy(&format, base + sizeof kMagic, 4);
  if (std::memcmp(base, kMagic, sizeof kMagic) != 0 || format != kFormat)
    return stale("it is not a companion of format " + std::to_string(kFormat));
  std::uint32_t length = 0, collections = 0;
  const char* header = framed_record(base, kMarkBytes, size, length);
  RecordReader index(header, header ? length : 0);
  std::int64_t written_at = 0;
  std::int32_t schema = 0;
  std::string build;
  if (!header || !index.get(written_at) || !index.get(schema) || !index.get_text(build) ||
      !index.get(collections) || !index.at_end())
    return make_error("storage_corrupt", path + ": a damaged header");
  if (written_at != generation)
    return stale("it was written at another generation of the index (" +
                 std::to_string(written_at) + ", the index is at " + std::to_string(generation) +
                 ")");
  // Another build may build chart sets from the rows otherwise, or check them otherwise.
  if (schema != latest_schema_version() || build.empty() || build != executable_build_id())
    return stale("it was written by another build of reebdex (" + build + ")");
  std::size_t at = kMarkBytes + kFrameBytes + length;
  for (std::uint32_t i = 0; i < collections; ++i) {
    const char* record = framed_record(base, at, size, length);
    RecordReader in(record, record ? length : 0);
    std::string uid;
    Section s;
    std::uint64_t bytes = 0;
    const bool whole = record && in.get_text(uid) && in.get(s.settings_generation) &&
                       in.get(s.models) && in.get(s.damaged) && in.get(bytes) && in.at_end() &&
                       size - (at + kFrameBytes + length) >= bytes;
    // Every record is framed: counts past what the bytes can frame are not believed (a reserve
    // of them would fail the opening instead of refusing the file).
    if (!whole || s.models > bytes / kFrameBytes || s.damaged > bytes / kFrameBytes - s.models)
      return make_error("storage_corrupt",
                        path + ": a damaged collection header at byte " + std::to_string(at));
    s.begin = at + kFrameBytes + length;
    s.end = s.begin + bytes;
    at = s.end;
    companion.sections_[uid] = s;
  }
  if (at != size || companion.sections_.size() != collections)
    return make_error("storage_corrupt", path + ": bytes past its last collection");
  return companion;
}

Result<CompanionCollection> ChartCompanion::collection(const std::string& uid,
                                                       std::int64_t settings_generation,
                                                       std::int64_t models,
                                                       std::pmr::memory_resource* resource) const {
  const auto found = sections_.find(uid);
  if (found == sections_.end()) return stale("it has no collection " + uid);
  const Section& s = found->second;
  if (s.settings_generation != settings_generation)
    return stale("it has collection " + uid + " at other settings");
  // A second check beside the generation, which one page of the file holds: the collection's
  // rows as SQLite counts them.
  if (std::uint64_t(models) != s.models + s.damaged)
    return stale("it has " + std::to_string(s.models + s.damaged) + " models of collection " + uid +
                 ", the index " + std::to_string(models));
  CompanionCollection out;
  out.ids.reserve(s.models);
  out.labels.reserve(s.models);
  out.charts.reserve(s.models);
  out.payloads.reserve(s.models);
  std::size_t at = s.begin;
  const auto damaged = [&] {
    return make_error("storage_corrupt",
                      path_ + ": a damaged record at byte " + std::to_string(at));
  };
  // Read once: the pages read leave this process as it goes (not the page cache), so that a
  // load holds a few of them at a time, not the collection.
  const auto page = std::size_t(sysconf(_SC_PAGESIZE));
  std::size_t released = s.begin / page * page;
  const auto release = [&](std::size_t upto) {
    const std::size_t until = upto / page * page;
    if (until > released)
      madvise(const_cast<char*>(base_ + released), until - released, MADV_DONTNEED);
    released = std::max(released, until);
  };
  for (std::uint64_t m = 0; m < s.models + s.damaged; ++m) {
    if (at - released >= kReleasedEvery) release(at);
    std::uint32_t length = 0;
    const char* record = framed_record(base_, at, s.end, length);
    if (!record) return damaged();
    RecordReader in(record, length);
    if (m < s.models) {
      if (!read_model(in, out, resource)) return damaged();
    } else {
      DamagedModel d;
      if (!in.get_text(d.id) || !in.get_text(d.reason) || !in.at_end()) return damaged();
      out.damaged.push_back(std::move(d));
    }
    at += kFrameBytes + length;
  }
  if (at != s.end) return damaged();
  release(s.end + page - 1);
  return out;
}

Result<std::size_t> write_chart_companion(const IndexSnapshot& snapshot, std::int64_t generation,
                                          const std::string& path, mode_t mode,
                                          const std::atomic<bool>& stop) {
  const std::string temporary = path + ".writing";
  if (auto room = lacks_room(snapshot, path)) return *room;
  std::remove(temporary.c_str());  // one a daemon killed while writing left
  // Made here, never followed through a link, with the index's own mode: it holds every id,
  // label and payload.
  const int fd =
      ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode & 0666);
  std::FILE* file = fd >= 0 ? fdopen(fd, "wb") : nullptr;
  if (!file) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    return make_error("io_error", "cannot write " + temporary + ": " + why);
  }
  fchmod(fd, mode & 0666);  // past the umask
  std::setvbuf(file, nullptr, _IOFBF, std::size_t(1) << 20);
  FramedWriter out(file);
  out.put(kMagic, sizeof kMagic);
  out.put(&kFormat, 4);
  std::string header;
  append_value(header, generation);
  append_value(header, std::int32_t(latest_schema_version()));
  append_text(header, executable_build_id());
  append_value(header, std::uint32_t(snapshot.collections.size()));
  out.write(header);
  bool whole = out.ok();
  for (const auto& c : snapshot.collections) whole = whole && write_collection(file, out, *c, stop);
  std::string failure = whole ? "" : std::strerror(errno);
  if (whole && (std::fflush(file) != 0 || ::fsync(fileno(file)) != 0))
    failure = std::strerror(errno);
  if (std::fclose(file) != 0 && failure.empty()) failure = std::strerror(errno);
  if (failure.empty() && std::rename(temporary.c_str(), path.c_str()) != 0)
    failure = std::strerror(errno);
  if (!failure.empty() || stop.load()) {
    std::remove(temporary.c_str());
    if (stop.load()) return make_error("cancelled", "the daemon is stopping");
    return make_error("io_error", "cannot write " + temporary + ": " + failure);
  }
  // The rename itself is durable once the directory is.
  std::filesystem::path directory = std::filesystem::path(path).parent_path();
  synced(directory.empty() ? "." : directory.string());
  return out.written();
}

}  // namespace reebdex
