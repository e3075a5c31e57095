// `reebdex index --db FILE --collection NAME [--labels CSV] PATH...`: bulk indexing, in parallel
// over the cores, with a progress line, skipping files whose content is already indexed, and a
// summary of failures by reason (exit 1 if any file failed, or any path or folder entry could not
// be read: server/mesh_files.h). With --url instead of --db, into a running daemon by imports
// (server/remote_import.h).
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "api/auth.h"
#include "catalog/catalog.h"
#include "core/base/parallel_for.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/labels_csv.h"
#include "server/mesh_files.h"
#include "server/opening_report.h"
#include "server/progress_bar.h"
#include "server/remote_import.h"
#include "server/setting_flags.h"
#include "storage/model_index.h"

namespace reebdex {
namespace {

// What `reebdex index` was asked to store.
struct IndexArguments {
  std::string db, collection, labels;  // labels: empty for none
  std::string url, key_file;           // --url: a running daemon instead of --db
  std::vector<std::string> paths;      // files and folders
  int threads = 0;                     // 0: one per core
  SettingTexts settings;               // for the meshes' analysis, and a collection it creates
};

struct IndexTally {
  std::atomic<int> added{0}, skipped{0};
  std::mutex mutex;
  std::map<std::string, std::vector<std::string>> failures;  // code -> "file: message"

  void fail(const std::string& code, const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex);
    failures[code].push_back(what);
  }
};

void index_one(Catalog& catalog, const std::string& collection, const MeshFile& file,
               const std::string& label, IndexTally& tally) {
  auto bytes = file_bytes(file.path);
  if (!bytes) return tally.fail(bytes.error().code, file.path + ": " + bytes.error().message);
  auto stored = catalog.put_model_if_changed(
      collection,
      {file.id, label, std::move(*bytes), mesh_format_from_name(file.path), std::nullopt, true});
  if (!stored) return tally.fail(stored.error().code, file.path + ": " + stored.error().message);
  ++(*stored ? tally.added : tally.skipped);
}

void print_summary(const IndexTally& tally, std::size_t files) {
  int failed = 0;
  for (const auto& [code, list] : tally.failures) failed += int(list.size());
  std::fprintf(stderr, "%zu files: %d indexed, %d unchanged (skipped), %d failed\n", files,
               tally.added.load(), tally.skipped.load(), failed);
  for (const auto& [code, list] : tally.failures) {
    std::fprintf(stderr, "  %s: %zu\n", code.c_str(), list.size());
    for (std::size_t i = 0; i < list.size() && i < 5; ++i)
      std::fprintf(stderr, "    %s\n", list[i].c_str());
    if (list.size() > 5) std::fprintf(stderr, "    ... and %zu more\n", list.size() - 5);
  }
}

std::optional<int> parse_index_arguments(int argc, char** argv, IndexArguments& args) {
  CommandApp app("index",
                 "Analyse and store meshes (folders recursively), skipping unchanged files.");
  add_required(app, "PATH", args.paths, "", "mesh files and folders of them");
  auto* db =
      app.add_option("--db", args.db, "the index file (created if missing)")->type_name("FILE");
  auto* url =
      app.add_option("--url", args.url, "a running daemon instead: its meshes are sent as imports")
          ->type_name("http://HOST:PORT");
  db->excludes(url);
  app.add_option("--key-file", args.key_file,
                 "with --url: the admin key's file (else REEBDEX_ADMIN_KEY)")
      ->type_name("FILE");
  add_required(app, "--collection", args.collection, "NAME", "the collection (created if missing)");
  app.add_option("--labels", args.labels, "file,class per mesh, by file name")
      ->type_name("labels.csv");
  add_whole_number(app, "--threads", args.threads, 0, 1024, "threads (0: one per core)");
  add_setting_flags(app, args.settings);
  if (auto exit_code = app.parse_line(argc, argv)) return exit_code;
  if (args.db.empty() == args.url.empty()) {
    std::fprintf(stderr,
                 "reebdex index: give --db FILE or --url http://HOST:PORT\n"
                 "see 'reebdex index --help' for its flags\n");
    return 2;
  }
  if (!args.url.empty() && !args.settings.empty()) {
    std::fprintf(stderr,
                 "reebdex index: with --url the daemon's collection keeps its own settings: "
                 "give them when creating it (POST /v1/collections)\n"
                 "see 'reebdex index --help' for its flags\n");
    return 2;
  }
  return std::nullopt;
}

int run_remote_index(const IndexArguments& args, const std::map<std::string, std::string>& labels) {
  // As `serve` reads its admin key: the file, else REEBDEX_ADMIN_KEY, else none.
  const Result<std::string> key = key_from(args.key_file, "REEBDEX_ADMIN_KEY");
  if (!key) {
    std::fprintf(stderr, "reebdex: %s\n", key.error().message.c_str());
    return 1;
  }
  const MeshFileSearch found = find_mesh_files(args.paths);
  RemoteTally remote;
  const int code =
      import_into_daemon({args.url, *key, args.collection}, found.files, labels, remote);
  IndexTally tally;
  tally.added = int(remote.done);
  for (const UnreadableEntry& entry : found.unreadable)
    tally.fail(entry.error.code, entry.path + ": " + entry.error.message);
  for (auto& [reason, list] : remote.failures)
    for (std::string& what : list) tally.fail(reason, std::move(what));
  print_summary(tally, found.files.size() + found.unreadable.size());
  return code != 0 || !tally.failures.empty() ? 1 : 0;
}

int run_index(const IndexArguments& args) {
  std::map<std::string, std::string> labels;
  if (!args.labels.empty()) {
    auto read = read_labels_csv(args.labels);
    if (!read) {
      std::fprintf(stderr, "reebdex: %s\n", read.error().message.c_str());
      return 1;
    }
    labels = std::move(*read);
  }
  if (!args.url.empty()) return run_remote_index(args, labels);
  auto index = ModelIndex::open(args.db);
  if (!index) {
    std::fprintf(stderr, "reebdex: %s: %s (%s)\n", args.db.c_str(), index.error().message.c_str(),
                 index.error().code.c_str());
    return 1;
  }
  report_opening(**index, args.db, "index");
  CatalogOptions options;
  options.defaults = settings_with(args.settings);
  Catalog catalog(**index, options, analyse_at_once);
  // A new collection gets the settings given; an existing one must already have them.
  if (auto opened = catalog.open_or_create_collection(args.collection, args.settings); !opened) {
    std::fprintf(stderr, "reebdex: %s (%s)\n", opened.error().message.c_str(),
                 opened.error().code.c_str());
    return 1;
  }
  const MeshFileSearch found = find_mesh_files(args.paths);
  const std::vector<MeshFile>& files = found.files;
  IndexTally tally;
  for (const UnreadableEntry& entry : found.unreadable)
    tally.fail(entry.error.code, entry.path + ": " + entry.error.message);
  ProgressBar progress("indexing", files.size());
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  parallel_for(files.size(), args.threads, [&](std::size_t i) {
    const std::string name = std::filesystem::path(files[i].path).filename().string();
    const auto label = labels.find(name);
    index_one(catalog, args.collection, files[i], label == labels.end() ? "" : label->second,
              tally);
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress.advance(++done);
  });
  progress.finish();
  print_summary(tally, files.size() + found.unreadable.size());
  return tally.failures.empty() ? 0 : 1;
}

}  // namespace

int run_index_command(int argc, char** argv) {
  IndexArguments args;
  if (auto exit_code = parse_index_arguments(argc, argv, args)) return *exit_code;
  return run_index(args);
}

}  // namespace reebdex
