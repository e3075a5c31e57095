// `reebdex reindex --db FILE`: recomputes every model's charts from its stored mesh (after a
// change of the signature algorithm), in parallel, keeping ids, labels and meshes.
#include <atomic>
#include <cstdio>
#include <mutex>

#include "core/base/parallel_for.h"
#include "server/analysis_options.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "server/progress_bar.h"
#include "storage/model_index.h"

namespace reebdex {

int run_reindex_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {});
  const auto db = line.value("db");
  if (!line.problem().empty() || !db) {
    std::fprintf(stderr, "usage: reebdex reindex --db FILE [--threads N]\n");
    return 2;
  }
  auto index = ModelIndex::open(*db);
  if (!index) {
    std::fprintf(stderr, "reebdex: %s\n", index.error().message.c_str());
    return 1;
  }
  struct Job {
    std::string collection, id;
  };
  std::vector<Job> jobs;
  for (const auto& c : (*index)->snapshot()->collections)
    for (const std::string& id : c->ids) jobs.push_back({c->name, id});
  const AnalysisOptions options = analysis_options(line);
  std::mutex mutex;
  std::vector<std::string> failures;
  std::size_t done = 0;
  ProgressBar progress("reindexing", jobs.size());
  parallel_for(jobs.size(), int(line.number("threads", 0)), [&](std::size_t i) {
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

}  // namespace reebdex
