#include "storage/model_index.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <system_error>

#include "storage/alias_writes.h"
#include "storage/chart_arena.h"
#include "storage/chart_companion.h"
#include "storage/chart_table.h"
#include "storage/collection_table.h"
#include "storage/exception_barrier.h"
#include "storage/index_generation.h"
#include "storage/index_writes.h"
#include "storage/mesh_compression.h"
#include "storage/model_table.h"
#include "storage/name_validation.h"
#include "storage/not_found_errors.h"
#include "storage/prepared_model.h"
#include "storage/published_snapshot.h"
#include "storage/schema_migrations.h"
#include "storage/snapshot_loading.h"
#include "storage/sqlite_transaction.h"
#include "storage/table_index_agreement.h"
#include "storage/thumbnail_table.h"

namespace reebdex {

struct ModelIndex::State {
  State(OpenedIndexFile f, std::shared_ptr<const IndexSnapshot> first)
      : connection(std::move(f.connection)),
        published(std::move(first)),
        read_only(f.read_only),
        unwritable(std::move(f.unwritable)),
        lock(std::move(f.lock)),
        replayed(std::move(f.replayed)) {}

  // Runs `change` in a write transaction and publishes its snapshot once COMMIT has succeeded;
  // on any failure the transaction is rolled back and the published snapshot stays as it was.
  template <class T, class Change>
  Result<T> write(Change&& change) {
    if (read_only) return read_only_refusal();
    std::lock_guard<std::mutex> lock(mutex);
    Result<SqliteTransaction> transaction = SqliteTransaction::begin(connection);
    if (!transaction) return transaction.error();
    Result<WriteOutcome<T>> outcome = change(connection, *published.load());
    if (!outcome) return outcome.error();
    Result<std::int64_t> written_at = index_generation(connection);
    if (!written_at) return written_at.error();
    Result<bool> committed = transaction->commit();
    if (!committed) return committed.error();
    published.store(std::move(outcome->snapshot));
    if (*written_at != generation) {
      companion_current = false;
      last_change = std::chrono::steady_clock::now();
    }
    generation = *written_at;
    return std::move(outcome->answer);
  }

  // Where loads and reindexes place chart sets (load_snapshot's charts_beside): the index's
  // path, or "" for the heap.
  std::string charts_beside;
  // The one connection, for writes and reads alike; the mutex serialises every use of it.
  std::mutex mutex;
  SqliteConnection connection;
  // Replaced only under `mutex`, read by anyone at any time.
  PublishedSnapshot published;
  const bool read_only;
  const std::string unwritable;
  std::string mended;  // by the opening, before any other use
  // The index's generation as of `published` (storage/index_generation.h), under `mutex`: the
  // companion is written only while the file's is still this one (no other process wrote it).
  std::int64_t generation = 0;
  std::string companion_path;      // "" for an index in memory or --no-charts-companion
  mode_t companion_mode = 0600;    // the index file's
  bool from_companion = false;     // the opening read it
  bool companion_current = false;  // it is what is published: read or written, no write since
  // The last write that changed the index, or the last try at writing the companion since.
  std::chrono::steady_clock::time_point last_change = std::chrono::steady_clock::now();
  std::string companion_refused;
  // A read-only index keeps writers out of its file, and reads a replayed copy when the file has
  // a WAL beside it (storage/index_opening.h).
  std::optional<IndexFileLock> lock;
  std::optional<ReplayedCopy> replayed;

  Error read_only_refusal() const {
    return make_error("read_only", unwritable.empty()
                                       ? "the index is open read-only: it takes no writes"
                                       : "the index file cannot be written (" + unwritable +
                                             "): it is served read-only and takes no writes");
  }
};

namespace {

// Reads refuse what no write could have stored, with the same "invalid_name" as writes.
// Names that may already be stored (storage/name_validation.h): new ones are checked where they
// are created (a collection here, a model inside its write).
std::optional<Error> check_names(const std::string& collection, const std::string* id) {
  if (auto error = check_existing_name(collection, "collection name")) return error;
  if (id) return check_existing_name(*id, "model id");
  return std::nullopt;
}

}  // namespace

ModelIndex::~ModelIndex() = default;

Result<std::unique_ptr<ModelIndex>> ModelIndex::open(const std::string& path,
                                                     const IndexOpenOptions& options) {
  return without_exceptions([&]() -> Result<std::unique_ptr<ModelIndex>> {
    // A WAL replayed on a copy may bring in no damage the file has not without it.
    const ReplayCheck whole = [](SqliteConnection& file) -> Result<ModelDamage> {
      Result<std::shared_ptr<const IndexSnapshot>> loaded = load_snapshot(file);
      if (!loaded) return loaded.error();
      return damage_of(**loaded);
    };
    Result<OpenedIndexFile> file = open_index_file(path, options, whole);
    if (!file) return file.error();
    // The load, and a migration's fill, read models through their unique index: it must hold
    // every row.
    Result<std::string> mended = mend_out_of_step_indexes(file->connection, path, !file->read_only);
    if (!mended) return mended.error();
    if (!file->read_only) {
      Result<int> migrated = migrate_schema(file->connection, schema_migrations());
      if (!migrated) return migrated.error();
    }
    const std::string charts_beside = options.charts_on_heap ? "" : path;
    const std::string companion = options.no_companion ? "" : chart_companion_path(path);
    Result<LoadedIndex> first = load_index(file->connection, charts_beside, companion);
    if (!first) return first.error();
    std::unique_ptr<ModelIndex> index(new ModelIndex());
    index->state_ = std::make_unique<State>(std::move(*file), std::move(first->snapshot));
    State& state = *index->state_;
    state.charts_beside = charts_beside;
    state.mended = std::move(*mended);
    state.generation = first->generation;
    state.companion_path = companion;
    state.from_companion = state.companion_current = first->from_companion;
    state.companion_refused = std::move(first->companion_refused);
    if (struct stat st{}; ::stat(path.c_str(), &st) == 0) state.companion_mode = st.st_mode;
    // A stale or damaged one only takes room, about as much as its successor will.
    if (!state.companion_refused.empty() && !state.read_only) {
      std::error_code ignored;
      std::filesystem::remove(companion, ignored);
    }
    return index;
  });
}

bool ModelIndex::read_only() const {
  return state_->read_only;
}

const std::string& ModelIndex::unwritable() const {
  return state_->unwritable;
}

const std::string& ModelIndex::mended() const {
  return state_->mended;
}

bool ModelIndex::loaded_from_companion() const {
  return state_->from_companion;
}

const std::string& ModelIndex::companion_refused() const {
  return state_->companion_refused;
}

bool ModelIndex::companion_due(std::chrono::seconds quiet) const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return !state_->read_only && !state_->companion_path.empty() && !state_->companion_current &&
         std::chrono::steady_clock::now() - state_->last_change >= quiet;
}

Result<std::size_t> ModelIndex::write_companion(const std::atomic<bool>& stop) {
  return without_exceptions([&]() -> Result<std::size_t> {
    std::shared_ptr<const IndexSnapshot> snapshot;
    std::int64_t generation = 0;
    {
      std::lock_guard<std::mutex> lock(state_->mutex);
      if (state_->read_only || state_->companion_path.empty()) return std::size_t(0);
      Result<std::int64_t> now = index_generation(state_->connection);
      if (!now) return now.error();
      if (*now != state_->generation)
        return make_error("companion_stale",
                          "another process wrote the index since it was loaded: the snapshot "
                          "served is not its rows (a restart reads them)");
      if (state_->companion_current) return std::size_t(0);
      snapshot = state_->published.load();
      generation = *now;
    }
    Result<std::size_t> written = write_chart_companion(
        *snapshot, generation, state_->companion_path, state_->companion_mode, stop);
    std::lock_guard<std::mutex> lock(state_->mutex);
    if (written && state_->generation == generation) state_->companion_current = true;
    // A failed try (a full disk) waits a quiet period again, as a write would.
    if (!written) state_->last_change = std::chrono::steady_clock::now();
    return written;
  });
}

std::shared_ptr<const IndexSnapshot> ModelIndex::snapshot() const {
  return state_->published.load();
}

Result<CollectionInfo> ModelIndex::create_collection(const std::string& name,
                                                     const CollectionSettings& settings) {
  return without_exceptions([&]() -> Result<CollectionInfo> {
    if (auto error = check_name(name, "collection name")) return *error;
    return state_->write<CollectionInfo>([&](SqliteConnection& c, const IndexSnapshot& current) {
      return insert_collection_write(c, current, name, settings);
    });
  });
}

Result<bool> ModelIndex::delete_collection(const std::string& name) {
  return without_exceptions([&]() -> Result<bool> {
    if (auto error = check_names(name, nullptr)) return *error;
    return state_->write<bool>([&](SqliteConnection& c, const IndexSnapshot& current) {
      return delete_collection_write(c, current, name);
    });
  });
}

Result<AliasInfo> ModelIndex::put_alias(const std::string& name, const std::string& collection) {
  return without_exceptions([&]() -> Result<AliasInfo> {
    if (auto error = check_name(name, "alias name")) return *error;
    if (auto error = check_names(collection, nullptr)) return *error;
    return state_->write<AliasInfo>([&](SqliteConnection& c, const IndexSnapshot& current) {
      return put_alias_write(c, current, name, collection);
    });
  });
}

Result<bool> ModelIndex::delete_alias(const std::string& name) {
  return without_exceptions([&]() -> Result<bool> {
    if (auto error = check_existing_name(name, "alias name")) return *error;
    return state_->write<bool>([&](SqliteConnection& c, const IndexSnapshot& current) {
      return delete_alias_write(c, current, name);
    });
  });
}

Result<ModelSummary> ModelIndex::put_model(const std::string& collection, const ModelToStore& model,
                                           bool replace,
                                           std::optional<CollectionVersion> prepared_against) {
  return without_exceptions([&]() -> Result<ModelSummary> {
    if (auto error = check_names(collection, nullptr)) return *error;
    Result<PreparedModel> prepared = prepare_model(model);
    if (!prepared) return prepared.error();
    prepared->prepared_against = std::move(prepared_against);
    return state_->write<ModelSummary>([&](SqliteConnection& c, const IndexSnapshot& current) {
      return put_model_write(c, current, collection, *prepared, replace);
    });
  });
}

Result<ReplaceOutcome> ModelIndex::replace_charts(const std::string& collection,
                                                  const CollectionSettings& settings,
                                                  const CollectionVersion& version,
                                                  const RebuiltCollection& rebuilt) {
  return without_exceptions([&]() -> Result<ReplaceOutcome> {
    if (auto error = check_names(collection, nullptr)) return *error;
    return state_->write<ReplaceOutcome>([&](SqliteConnection& c, const IndexSnapshot& current) {
      return replace_charts_write(c, current, collection, settings, version, rebuilt,
                                  chart_arena_beside(state_->charts_beside));
    });
  });
}

Result<bool> ModelIndex::delete_model(const std::string& collection, const std::string& id) {
  return without_exceptions([&]() -> Result<bool> {
    if (auto error = check_names(collection, &id)) return *error;
    return state_->write<bool>([&](SqliteConnection& c, const IndexSnapshot& current) {
      return delete_model_write(c, current, collection, id);
    });
  });
}

Result<ModelSummary> ModelIndex::set_payload(const std::string& collection, const std::string& id,
                                             SharedPayload payload) {
  return without_exceptions([&]() -> Result<ModelSummary> {
    if (auto error = check_names(collection, &id)) return *error;
    return state_->write<ModelSummary>([&](SqliteConnection& c, const IndexSnapshot& current) {
      return set_payload_write(c, current, collection, id, payload);
    });
  });
}

Result<std::vector<CollectionInfo>> ModelIndex::collections() {
  return without_exceptions([&]() -> Result<std::vector<CollectionInfo>> {
    std::lock_guard<std::mutex> lock(state_->mutex);
    Result<std::vector<CollectionRow>> rows = all_collections(state_->connection);
    if (!rows) return rows.error();
    std::vector<CollectionInfo> infos;
    for (CollectionRow& row : *rows) infos.push_back(std::move(row.info));
    return infos;
  });
}

Result<CollectionInfo> ModelIndex::collection(const std::string& name) {
  return without_exceptions([&]() -> Result<CollectionInfo> {
    if (auto error = check_names(name, nullptr)) return *error;
    std::lock_guard<std::mutex> lock(state_->mutex);
    Result<CollectionRow> row = existing_collection(state_->connection, name);
    if (!row) return row.error();
    return row->info;
  });
}

Result<std::vector<ModelSummary>> ModelIndex::models(const std::string& collection,
                                                     std::int64_t offset, std::int64_t limit,
                                                     std::int64_t* total) {
  return without_exceptions([&]() -> Result<std::vector<ModelSummary>> {
    if (auto error = check_names(collection, nullptr)) return *error;
    std::lock_guard<std::mutex> lock(state_->mutex);
    Result<CollectionRow> row = existing_collection(state_->connection, collection);
    if (!row) return row.error();
    if (total) *total = row->info.models;
    // Out-of-range paging gives an empty page, never "all rows" (SQLite's LIMIT -1).
    return model_page(state_->connection, row->row, std::max<std::int64_t>(offset, 0),
                      std::max<std::int64_t>(limit, 0));
  });
}

namespace {

// The model's row, "collection_not_found" or "model_not_found"; under the connection's mutex.
Result<FoundModel> existing_model(SqliteConnection& connection, const std::string& collection,
                                  const std::string& id) {
  Result<CollectionRow> row = existing_collection(connection, collection, ModelCount::skipped);
  if (!row) return row.error();
  Result<std::optional<FoundModel>> found = find_model(connection, row->row, id);
  if (!found) return found.error();
  if (!*found) return model_not_found(collection, id);
  return std::move(**found);
}

}  // namespace

Result<ModelSummary> ModelIndex::model(const std::string& collection, const std::string& id) {
  return without_exceptions([&]() -> Result<ModelSummary> {
    if (auto error = check_names(collection, &id)) return *error;
    std::lock_guard<std::mutex> lock(state_->mutex);
    Result<FoundModel> found = existing_model(state_->connection, collection, id);
    if (!found) return found.error();
    return found->summary;
  });
}

Result<std::vector<StoredChart>> ModelIndex::charts(const std::string& collection,
                                                    const std::string& id) {
  return without_exceptions([&]() -> Result<std::vector<StoredChart>> {
    if (auto error = check_names(collection, &id)) return *error;
    std::lock_guard<std::mutex> lock(state_->mutex);
    Result<FoundModel> found = existing_model(state_->connection, collection, id);
    if (!found) return found.error();
    Result<ChartReader> reader = ChartReader::prepare(state_->connection);
    if (!reader) return reader.error();
    return reader->charts_of(found->row);
  });
}

Result<StoredMesh> ModelIndex::mesh(const std::string& collection, const std::string& id) {
  return without_exceptions([&]() -> Result<StoredMesh> {
    if (auto error = check_names(collection, &id)) return *error;
    Result<std::optional<CompressedMesh>> found = std::optional<CompressedMesh>();
    {
      std::lock_guard<std::mutex> lock(state_->mutex);
      Result<CollectionRow> row =
          existing_collection(state_->connection, collection, ModelCount::skipped);
      if (!row) return row.error();
      found = find_mesh(state_->connection, row->row, id);
    }
    if (!found) return found.error();
    if (!*found) return model_not_found(collection, id);
    // Decompressed and hashed outside the lock: milliseconds the other users need not wait.
    // zlib's own check misses a whole BLOB of another model written in its place (a stale or
    // misplaced page): only the content hash tells the bytes are this model's.
    Result<std::string> bytes = decompress_mesh((*found)->data, (*found)->size);
    if (!bytes && bytes.error().code != "storage_corrupt") return bytes.error();
    if (!bytes || sha256_hex(*bytes) != (*found)->content_hash)
      return make_error("model_damaged",
                        "model " + id + " of " + collection + ": its stored mesh " +
                            (bytes ? "does not match its content hash"
                                   : "cannot be read (" + bytes.error().message + ")") +
                            "; storing the mesh again (PUT) mends it");
    return StoredMesh{std::move(*bytes), mesh_format_from_name((*found)->format),
                      std::move((*found)->label), std::move((*found)->content_hash)};
  });
}

Result<std::string> ModelIndex::thumbnail(const std::string& collection, const std::string& id) {
  return without_exceptions([&]() -> Result<std::string> {
    if (auto error = check_names(collection, &id)) return *error;
    std::lock_guard<std::mutex> lock(state_->mutex);
    Result<CollectionRow> row =
        existing_collection(state_->connection, collection, ModelCount::skipped);
    if (!row) return row.error();
    bool model_found = false;
    Result<std::optional<std::string>> png =
        find_thumbnail(state_->connection, row->row, id, &model_found);
    if (!png) return png.error();
    if (!model_found) return model_not_found(collection, id);
    if (!*png)
      return make_error("thumbnail_missing", "model " + id + " of " + collection +
                                                 " was stored before thumbnails were made: "
                                                 "'reebdex reindex' makes them");
    return std::move(**png);
  });
}

Result<std::optional<std::string>> ModelIndex::model_with_content(const std::string& collection,
                                                                  const std::string& content_hash) {
  return without_exceptions([&]() -> Result<std::optional<std::string>> {
    if (auto error = check_names(collection, nullptr)) return *error;
    std::lock_guard<std::mutex> lock(state_->mutex);
    Result<CollectionRow> row =
        existing_collection(state_->connection, collection, ModelCount::skipped);
    if (!row) return row.error();
    return find_model_with_content(state_->connection, row->row, content_hash);
  });
}

Result<std::optional<std::string>> ModelIndex::content_hash(const std::string& collection,
                                                            const std::string& id) {
  Result<ModelSummary> found = model(collection, id);
  if (found) return std::optional<std::string>(found->content_hash);
  if (found.error().code == "model_not_found") return std::optional<std::string>();
  return found.error();
}

Result<bool> ModelIndex::write_copy(const std::string& path) {
  return without_exceptions([&]() -> Result<bool> {
    if (path.empty()) return make_error("storage_error", "no path given for the copy");
    // SQLite refuses an existing file too, but says only "output file already exists".
    std::error_code error;
    const auto type = std::filesystem::symlink_status(path, error).type();
    if (type != std::filesystem::file_type::not_found && type != std::filesystem::file_type::none)
      return make_error("storage_error",
                        path + " already exists; a copy is never written over a file");
    std::lock_guard<std::mutex> lock(state_->mutex);
    Result<SqliteStatement> vacuum = state_->connection.prepare("VACUUM INTO ?1");
    if (!vacuum) return vacuum.error();
    Result<bool> done = vacuum->bind_text(1, path).run();
    if (!done)
      return make_error(done.error().code,
                        "copying the index to " + path + ": " + done.error().message);
    return true;
  });
}

}  // namespace reebdex
