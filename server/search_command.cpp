// `reebdex search --db FILE --collection NAME [-k N] [--json] MESH`, and the listings
// `reebdex collections --db FILE` and `reebdex models --db FILE --collection NAME`.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "api/model_json.h"
#include "core/matching/ranking.h"
#include "server/analysis_options.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "server/matching_options.h"
#include "storage/model_index.h"

namespace reebdex {
namespace {

int fail(const Error& e) {
  std::fprintf(stderr, "reebdex: %s (%s)\n", e.message.c_str(), e.code.c_str());
  return 1;
}

Result<std::unique_ptr<ModelIndex>> open_index(const CommandLine& line) {
  const auto db = line.value("db");
  if (!db) return make_error("usage", "--db FILE is required");
  if (!std::ifstream(*db)) return make_error("io_error", "no index at " + *db);
  return ModelIndex::open(*db);
}

}  // namespace

int run_search_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {"json"});
  const auto collection = line.value("collection");
  if (!line.problem().empty() || !collection || line.positional().size() != 1) {
    std::fprintf(stderr,
                 "usage: reebdex search --db FILE --collection NAME [-k N] [--json] MESH\n");
    return 2;
  }
  auto index = open_index(line);
  if (!index) return fail(index.error());
  const auto snapshot = (*index)->snapshot();
  const auto models = snapshot->find(*collection);
  if (!models) return fail(make_error("collection_not_found", "no collection " + *collection));
  auto query = analyse_mesh_file(line.positional()[0], analysis_options(line));
  if (!query) return fail(query.error());
  auto matching = matching_options(line);
  if (!matching) return fail(matching.error());
  const int k = int(line.number("k", 10));
  const auto ranked = rank_models(chart_set(query->signature), models->charts, k, *matching);
  if (line.has("json")) {
    std::cout << nlohmann::json{{"results", ranked_to_json(ranked, *models)}}.dump() << '\n';
    return 0;
  }
  std::printf("| rank | id | label | distance |\n|---:|---|---|---:|\n");
  for (std::size_t i = 0; i < ranked.size(); ++i)
    std::printf("| %zu | %s | %s | %.5f |\n", i + 1, models->ids[ranked[i].index].c_str(),
                models->labels[ranked[i].index].c_str(), ranked[i].distance);
  return 0;
}

int run_collections_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {});
  auto index = open_index(line);
  if (!index) return fail(index.error());
  auto list = (*index)->collections();
  if (!list) return fail(list.error());
  for (const CollectionInfo& c : *list)
    std::printf("%s\t%lld models\tcreated %s\n", c.name.c_str(), static_cast<long long>(c.models),
                c.created_at.c_str());
  return 0;
}

int run_models_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {});
  const auto collection = line.value("collection");
  if (!collection) {
    std::fprintf(stderr,
                 "usage: reebdex models --db FILE --collection NAME [--offset N] [--limit N]\n");
    return 2;
  }
  auto index = open_index(line);
  if (!index) return fail(index.error());
  std::int64_t total = 0;
  auto list = (*index)->models(*collection, std::int64_t(line.number("offset", 0)),
                               std::int64_t(line.number("limit", 1000)), &total);
  if (!list) return fail(list.error());
  for (const ModelSummary& m : *list)
    std::printf("%s\t%s\t%d vertices\t%d charts\tgenus %d\n", m.id.c_str(), m.label.c_str(),
                m.vertices, m.charts, m.genus);
  std::fprintf(stderr, "%zu of %lld models\n", list->size(), static_cast<long long>(total));
  return 0;
}

}  // namespace reebdex
