// `reebdex reindex --db FILE [--collection NAME] [--set KEY=VALUE]...`: recomputes models'
// charts from their stored meshes (after a change of the signature algorithm, or of settings),
// in parallel, keeping ids, labels and meshes.
#include <cstdio>
#include <optional>

#include "catalog/catalog.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/opening_report.h"
#include "server/progress_bar.h"
#include "server/setting_flags.h"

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
  IndexOpenOptions existing;
  existing.create = false;  // a reindex of a missing file has nothing to do: it creates none
  auto index = ModelIndex::open(args.db, existing);
  if (!index) {
    std::fprintf(stderr, "reebdex: %s (%s)\n", index.error().message.c_str(),
                 index.error().code.c_str());
    return 1;
  }
  report_opening(**index, args.db, "reindex");
  CatalogOptions options;
  options.reindex_threads = args.threads;
  Catalog catalog(**index, options, analyse_at_once);
  std::vector<std::string> names;
  if (!args.collection.empty()) {
    names.push_back(args.collection);
  } else {
    for (const auto& c : (*index)->snapshot()->collections) names.push_back(c->name);
  }
  int failed = 0;
  for (const std::string& name : names) {
    const auto collection = (*index)->snapshot()->find(name);
    ProgressBar progress("reindexing " + name, collection ? collection->models.size() : 0);
    auto report = catalog.reindex(name, args.settings,
                                  [&](std::size_t done, std::size_t) { progress.advance(done); });
    progress.finish();
    if (!report) {
      std::fprintf(stderr, "reebdex: %s: %s (%s)\n", name.c_str(), report.error().message.c_str(),
                   report.error().code.c_str());
      ++failed;
      continue;
    }
    std::string changed;
    for (const std::string& setting : report->changed_settings)
      changed += (changed.empty() ? "" : ", ") + setting + " = " +
                 setting_text(report->info.settings, setting);
    std::fprintf(stderr, "%s: %zu models reindexed in %.1f s (%zu analyses)%s%s\n", name.c_str(),
                 report->models, report->seconds, report->analyses, changed.empty() ? "" : "; now ",
                 changed.c_str());
  }
  return failed == 0 ? 0 : 1;
}

}  // namespace

int run_reindex_command(int argc, char** argv) {
  ReindexArguments args;
  if (auto exit_code = parse_reindex_arguments(argc, argv, args)) return *exit_code;
  return run_reindex(args);
}

}  // namespace reebdex
