// `reebdex search --db FILE --collection NAME [-k N] [--json] MESH`, and the listings
// `reebdex collections --db FILE` and `reebdex models --db FILE --collection NAME`.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "api/json_text.h"
#include "api/model_json.h"
#include "catalog/catalog.h"
#include "core/matching/rigid_distance.h"
#include "core/matching/spectral_distance.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/mesh_files.h"
#include "server/opening_report.h"
#include "server/setting_flags.h"
#include "storage/model_index.h"

namespace reebdex {
namespace {

// What `reebdex search` was asked; the analysis and ranking settings are the collection's.
struct SearchArguments {
  std::string db, collection, mesh;
  int k = 10;
  bool json = false;
  std::string mode = "global";
};

// What `reebdex models` was asked to list.
struct ModelsArguments {
  std::string db, collection;
  std::optional<std::string> remove;  // --delete ID
  std::int64_t offset = 0, limit = 1000;
};

int fail(const Error& e) {
  std::fprintf(stderr, "reebdex: %s (%s)\n", e.message.c_str(), e.code.c_str());
  return 1;
}

// These commands only read (but `models --delete`): the file is never created, converted or
// written.
Result<std::unique_ptr<ModelIndex>> open_index(const std::string& db, const std::string& command,
                                               bool writes = false) {
  IndexOpenOptions options;
  options.create = false;
  options.read_only = !writes;
  auto index = ModelIndex::open(db, options);
  if (index) report_opening(**index, db, command);
  return index;
}

void add_db_flag(CLI::App& app, std::string& db) {
  add_required(app, "--db", db, "FILE", "the index file");
}

void add_collection_flag(CLI::App& app, std::string& collection) {
  add_required(app, "--collection", collection, "NAME", "the collection");
}

std::optional<int> parse_search_arguments(int argc, char** argv, SearchArguments& args) {
  CommandApp app("search", "The most similar models of a collection to a mesh.");
  add_required(app, "MESH", args.mesh, "", "the query mesh");
  add_db_flag(app, args.db);
  add_collection_flag(app, args.collection);
  add_whole_number(app, "-k", args.k, 1, 1000, "how many results");
  app.add_flag("--json", args.json, "print the results, with their chart matches, as JSON");
  app.add_option("--mode", args.mode,
                 "global (whole shapes), or partial: how well each model contains the mesh, "
                 "analysed as a part (its cuts capped)")
      ->check(CLI::IsMember({"global", "partial"}))
      ->capture_default_str();
  refuse_setting_flags(app,
                       "a search is analysed and ranked with its collection's own settings; "
                       "'reebdex reindex --set NAME=VALUE' changes them");
  return app.parse_line(argc, argv);
}

// A part of a distance to 5 decimals, or "-" when the model has none (`none`).
std::string distance_part(double part, double none) {
  if (part == none) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.5f", part);
  return text;
}

// What the table was ranked with: under ranking auto, the agreement that chose the rigid weight
// (partial mode: the charts alone, no weights).
void print_weights(const std::string& ranking, const std::optional<TermWeights>& weights) {
  if (!weights) return;
  const TermWeights& w = *weights;
  std::printf("\nranking %s: rigid_weight %.4f, spectral_weight %.4f", ranking.c_str(),
              w.rigid_weight, w.spectral_weight);
  if (w.agreement)
    std::printf(" (agreement intrinsic %.4f, extrinsic %.4f over %zu models; measured at %zu)",
                w.agreement->intrinsic, w.agreement->extrinsic, w.agreement->models,
                w.measured_at_models);
  std::printf("\n");
}

int run_search(const SearchArguments& args) {
  auto index = open_index(args.db, "search");
  if (!index) return fail(index.error());
  Catalog catalog(**index, {}, analyse_at_once);
  auto bytes = file_bytes(args.mesh);
  if (!bytes) return fail(bytes.error());
  // Analysed and ranked with the collection's own settings.
  SearchScope scope(args.k);
  scope.mode = *match_mode_named(args.mode);  // checked by the parser
  auto answer = catalog.search(args.collection, *bytes, mesh_format_from_name(args.mesh), scope);
  if (!answer) return fail(answer.error());
  const CollectionSnapshot& collection = *answer->collection;
  if (args.json) {
    std::cout << json_text({{"mode", args.mode},
                            {"results", ranked_to_json(answer->ranked, collection)},
                            {"weights", term_weights_to_json(answer->weights)}})
              << '\n';
    return 0;
  }
  // The distance as the collection ranks, then its three parts ("-": a model without that term).
  std::printf(
      "| rank | id | label | distance | rcu | spectral | rigid |\n"
      "|---:|---|---|---:|---:|---:|---:|\n");
  for (std::size_t i = 0; i < answer->ranked.size(); ++i) {
    const RankedModel& r = answer->ranked[i];
    const std::size_t at = std::size_t(r.index);
    std::printf("| %zu | %s | %s | %.5f | %.5f | %s | %s |\n", i + 1,
                collection.models.id(at).c_str(), collection.models.label(at).c_str(), r.distance,
                r.rcu, distance_part(r.spectral, kNoSpectralDistance).c_str(),
                distance_part(r.rigid, kNoRigidDistance).c_str());
  }
  print_weights(setting_text(collection.settings, "ranking"), answer->weights);
  return 0;
}

// For names stored by an earlier version that no URL can name ("a/b": docs/storage.md, Names); the
// daemon must be stopped, since it holds the index.
void add_delete_flag(CLI::App& app, std::optional<std::string>& name, const std::string& what) {
  app.add_option("--delete", name, "delete the " + what + " of this name first")->type_name("NAME");
}

// Opens the index (for writing only to delete) and deletes `name` with `remove` if asked.
template <class Remove>
Result<std::unique_ptr<ModelIndex>> open_deleting(const std::string& db, const std::string& command,
                                                  const std::optional<std::string>& name,
                                                  const std::string& what, Remove remove) {
  auto index = open_index(db, command, name.has_value());
  if (!index || !name) return index;
  Catalog catalog(**index, {}, analyse_at_once);
  if (Result<bool> deleted = remove(catalog, *name); !deleted) return deleted.error();
  std::fprintf(stderr, "deleted %s %s\n", what.c_str(), name->c_str());
  return index;
}

struct CollectionsArguments {
  std::string db;
  std::optional<std::string> remove;  // --delete NAME
};

std::optional<int> parse_collections_arguments(int argc, char** argv, CollectionsArguments& args) {
  CommandApp app("collections",
                 "The collections of an index, with their model counts and rankings.");
  add_db_flag(app, args.db);
  add_delete_flag(app, args.remove, "collection");
  return app.parse_line(argc, argv);
}

int run_collections(const CollectionsArguments& args) {
  auto index =
      open_deleting(args.db, "collections", args.remove, "collection",
                    [](Catalog& c, const std::string& name) { return c.delete_collection(name); });
  if (!index) return fail(index.error());
  auto list = Catalog(**index, {}, analyse_at_once).collections();
  if (!list) return fail(list.error());
  for (const CollectionInfo& c : *list)
    std::printf("%s\t%lld models\tcreated %s\tranking %s\n", c.name.c_str(),
                static_cast<long long>(c.models), c.created_at.c_str(),
                setting_text(c.settings, "ranking").c_str());
  return 0;
}

std::optional<int> parse_models_arguments(int argc, char** argv, ModelsArguments& args) {
  CommandApp app("models", "A page of a collection's models, by id.");
  add_db_flag(app, args.db);
  add_collection_flag(app, args.collection);
  add_whole_number(app, "--offset", args.offset, 0, 1'000'000'000'000, "models skipped");
  add_whole_number(app, "--limit", args.limit, 1, 1'000'000'000, "models listed at most");
  add_delete_flag(app, args.remove, "model");
  return app.parse_line(argc, argv);
}

int run_models(const ModelsArguments& args) {
  auto index = open_deleting(
      args.db, "models", args.remove, "model",
      [&](Catalog& c, const std::string& id) { return c.delete_model(args.collection, id); });
  if (!index) return fail(index.error());
  Catalog catalog(**index, {}, analyse_at_once);
  auto page = catalog.models(args.collection, args.offset, args.limit);
  if (!page) return fail(page.error());
  for (const ModelSummary& m : page->models)
    std::printf("%s\t%s\t%d vertices\t%d charts\tgenus %d\n", m.id.c_str(), m.label.c_str(),
                m.vertices, m.charts, m.genus);
  std::fprintf(stderr, "%zu of %lld models\n", page->models.size(),
               static_cast<long long>(page->total));
  return 0;
}

}  // namespace

int run_search_command(int argc, char** argv) {
  SearchArguments args;
  if (auto exit_code = parse_search_arguments(argc, argv, args)) return *exit_code;
  return run_search(args);
}

int run_collections_command(int argc, char** argv) {
  CollectionsArguments args;
  if (auto exit_code = parse_collections_arguments(argc, argv, args)) return *exit_code;
  return run_collections(args);
}

int run_models_command(int argc, char** argv) {
  ModelsArguments args;
  if (auto exit_code = parse_models_arguments(argc, argv, args)) return *exit_code;
  return run_models(args);
}

}  // namespace reebdex
