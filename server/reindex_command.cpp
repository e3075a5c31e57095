// `reebdex reindex --db FILE [--collection NAME] [--set KEY=VALUE]...`: recomputes models'
// charts from their stored meshes (after a change of the signature algorithm, or of settings),
// in parallel, keeping ids, labels and meshes.
#include <atomic>
#include <cstdio>
#include <mutex>
#include <optional>

#include "core/base/parallel_for.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/progress_bar.h"
#include "server/setting_flags.h"
#include "storage/model_index.h"

namespace reebdex {
namespace {

// What `reebdex reindex` was asked to recompute.
struct ReindexArguments {
  std::string db;
  std::string collection;  // empty: every collection
  SettingTexts settings;   // the --set changes
  int threads = 0;         // 0: one per core
};

std::optional<int> parse_reindex_arguments(int argc, char** argv, ReindexArguments& args) {
  CommandApp app("reindex", "Recompute every signature from the stored meshes.");
  add_required(app, "--db", args.db, "FILE", "the index file");
  app.add_option("--collection", args.collection, "only this collection (default: all)")
      ->type_name("NAME");
  add_setting_assignments(app, args.settings);
  add_whole_number(app, "--threads", args.threads, 0, 1024, "threads (0: one per core)");
  refuse_setting_flags(app, "reindex takes a setting as --set NAME=VALUE");
  return app.parse_line(argc, argv);
}

int run_reindex(const ReindexArguments& args) {
  auto index = ModelIndex::open(args.db);
  if (!index) {
    std::fprintf(stderr, "reebdex: %s\n", index.error().message.c_str());
    return 1;
  }
  struct Job {
    std::string collection, id;
  };
  std::vector<Job> jobs;
  const auto snapshot = (*index)->snapshot();
  if (!args.collection.empty() && !snapshot->find(args.collection)) {
    std::fprintf(stderr, "reebdex: no collection %s (collection_not_found)\n",
                 args.collection.c_str());
    return 1;
  }
  for (const auto& c : snapshot->collections)
    if (args.collection.empty() || c->name == args.collection)
      for (const std::string& id : c->ids) jobs.push_back({c->name, id});
  const AnalysisOptions options = settings_with(args.settings).analysis;
  std::mutex mutex;
  std::vector<std::string> failures;
  std::size_t done = 0;
  ProgressBar progress("reindexing", jobs.size());
  parallel_for(jobs.size(), args.threads, [&](std::size_t i) {
    const Job& job = jobs[i];
    std::string failure;
    auto mesh = (*index)->mesh(job.collection, job.id);
    if (!mesh) {
      failure = mesh.error().message;
    } else if (auto analysis = analyse_mesh_bytes(mesh->bytes, mesh->format, options); !analysis) {
      failure = analysis.error().code + ": " + analysis.error().message;
    } else if (auto put = (*index)->put_model(
                   job.collection, {job.id, mesh->label, mesh->bytes, mesh->format, &*analysis},
                   true);
               !put) {
      failure = put.error().message;
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (!failure.empty()) failures.push_back(job.collection + "/" + job.id + ": " + failure);
    progress.advance(++done);
  });
  progress.finish();
  std::fprintf(stderr, "%zu models reindexed, %zu failed\n", jobs.size() - failures.size(),
               failures.size());
  for (const auto& f : failures) std::fprintf(stderr, "  %s\n", f.c_str());
  return failures.empty() ? 0 : 1;
}

}  // namespace

int run_reindex_command(int argc, char** argv) {
  ReindexArguments args;
  if (auto exit_code = parse_reindex_arguments(argc, argv, args)) return *exit_code;
  return run_reindex(args);
}

}  // namespace reebdex
