// `reebdex index --db FILE --collection NAME [--labels CSV] PATH...`: bulk indexing, in parallel
// over the cores, with a progress line, skipping files whose content is already indexed, and a
// summary of failures by reason (exit 1 if any file failed).
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/base/parallel_for.h"
#include "server/analysis_options.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "server/labels_csv.h"
#include "server/mesh_files.h"
#include "server/progress_bar.h"
#include "storage/model_index.h"

namespace reebdex {
namespace {

struct IndexTally {
  std::atomic<int> added{0}, skipped{0};
  std::mutex mutex;
  std::map<std::string, std::vector<std::string>> failures;  // code -> "file: message"

  void fail(const std::string& code, const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex);
    failures[code].push_back(what);
  }
};

void index_one(ModelIndex& index, const std::string& collection, const MeshFile& file,
               const std::string& label, const AnalysisOptions& options, IndexTally& tally) {
  auto bytes = file_bytes(file.path);
  if (!bytes) return tally.fail(bytes.error().code, file.path + ": " + bytes.error().message);
  auto stored = index.content_hash(collection, file.id);
  if (stored && stored->has_value() && **stored == sha256_hex(*bytes)) {
    ++tally.skipped;
    return;
  }
  const MeshFormat format = mesh_format_from_name(file.path);
  auto analysis = analyse_mesh_bytes(*bytes, format, options);
  if (!analysis)
    return tally.fail(analysis.error().code, file.path + ": " + analysis.error().message);
  auto put = index.put_model(collection, {file.id, label, *bytes, format, &*analysis}, true);
  if (!put) return tally.fail(put.error().code, file.path + ": " + put.error().message);
  ++tally.added;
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

}  // namespace

int run_index_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {});
  const auto db = line.value("db"), collection = line.value("collection");
  if (!line.problem().empty() || !db || !collection || line.positional().empty()) {
    std::fprintf(
        stderr,
        "usage: reebdex index --db FILE --collection NAME [--labels CSV] [--threads N] PATH...\n");
    return 2;
  }
  std::map<std::string, std::string> labels;
  if (auto path = line.value("labels")) {
    auto read = read_labels_csv(*path);
    if (!read) {
      std::fprintf(stderr, "reebdex: %s\n", read.error().message.c_str());
      return 1;
    }
    labels = std::move(*read);
  }
  auto index = ModelIndex::open(*db);
  if (!index) {
    std::fprintf(stderr, "reebdex: %s: %s\n", db->c_str(), index.error().message.c_str());
    return 1;
  }
  if (!(*index)->collection(*collection)) {
    auto created = (*index)->create_collection(*collection);
    if (!created) {
      std::fprintf(stderr, "reebdex: %s\n", created.error().message.c_str());
      return 1;
    }
  }
  std::vector<std::string> missing;
  const std::vector<MeshFile> files = find_mesh_files(line.positional(), missing);
  IndexTally tally;
  for (const auto& m : missing) tally.fail("io_error", m + ": no such file or folder");
  const AnalysisOptions options = analysis_options(line);
  ProgressBar progress("indexing", files.size());
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  parallel_for(files.size(), int(line.number("threads", 0)), [&](std::size_t i) {
    const std::string name = std::filesystem::path(files[i].path).filename().string();
    const auto label = labels.find(name);
    index_one(**index, *collection, files[i], label == labels.end() ? "" : label->second, options,
              tally);
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress.advance(++done);
  });
  progress.finish();
  print_summary(tally, files.size() + missing.size());
  return tally.failures.empty() ? 0 : 1;
}

}  // namespace reebdex
