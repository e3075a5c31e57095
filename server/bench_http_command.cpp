// The HTTP benchmarks of README: `reebdex bench-fill` builds a collection of N models from copies
// of real ones (analysed once), and `reebdex bench-http` measures end-to-end search latency
// (upload, analysis, ranking, answer) with C concurrent clients against a running daemon.
#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

#include "api/url_text.h"
#include "catalog/catalog.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/latency_percentile.h"
#include "server/mesh_files.h"
#include "server/setting_flags.h"
#include "storage/model_copies.h"
#include "storage/model_index.h"

namespace reebdex {
namespace {

// What `reebdex bench-fill` was asked to build.
struct BenchFillArguments {
  std::string db, collection;
  std::size_t models = 0;
  std::vector<std::string> meshes;  // the sources, analysed once each
  SettingTexts settings;
  bool by_sql = false;  // each source stored once, then copied by SQL with perturbed samples
  int buckets = 0;      // copies spread over labels and payloads (add_model_copies)
};

// What `reebdex bench-http` was asked to measure.
struct BenchHttpArguments {
  int port = 0;
  std::string collection, mesh;
  int clients = 1, requests = 50;
  int seconds = 0;  // when set, each client searches until then instead of `requests` in all
  std::string mode = "global";
  std::vector<std::string> labels, filters;  // the searches' ?label= and ?filter=
};

std::optional<int> parse_bench_fill_arguments(int argc, char** argv, BenchFillArguments& args) {
  CommandApp app("bench-fill", "A collection of N models made of copies of real ones.");
  add_required(app, "MESH", args.meshes, "", "the meshes copied");
  add_required(app, "--db", args.db, "FILE", "the index file");
  add_required(app, "--collection", args.collection, "NAME", "the collection (created if missing)");
  add_whole_number(app, "--models", args.models, 1, 10'000'000, "models stored")
      ->required()
      ->default_str("");
  add_setting_flags(app, args.settings);
  app.add_flag("--copies-by-sql", args.by_sql,
               "store each mesh once, then copy it by SQL with its samples perturbed by up to 5 %: "
               "minutes for a million models, where storing each copy takes hours");
  add_whole_number(app, "--buckets", args.buckets, 1, 1'000'000,
                   "put copy i in bucket b = i mod N: labelled LABEL-b and given the payload "
                   "{\"bucket\": b, \"copy\": i}, so that a filter on one bucket keeps 1/N");
  return app.parse_line(argc, argv);
}

std::optional<int> parse_bench_http_arguments(int argc, char** argv, BenchHttpArguments& args) {
  CommandApp app("bench-http", "End-to-end search latency against a running daemon.");
  add_required(app, "MESH", args.mesh, "", "the query mesh");
  add_whole_number(app, "--port", args.port, 1, 65535, "the daemon's port on 127.0.0.1")
      ->required()
      ->default_str("");
  add_required(app, "--collection", args.collection, "NAME", "the collection searched");
  add_whole_number(app, "--clients", args.clients, 1, 10000, "concurrent clients");
  add_whole_number(app, "--requests", args.requests, 1, 100'000'000, "searches in all");
  add_whole_number(app, "--seconds", args.seconds, 0, 86'400,
                   "search for this long instead (each client one search after another)");
  app.add_option("--mode", args.mode, "the searches' ?mode=: global or partial (a part's search)")
      ->check(CLI::IsMember({"global", "partial"}))
      ->capture_default_str();
  app.add_option("--label", args.labels, "search only models with one of these labels");
  app.add_option("--filter", args.filters, "search only models whose payload has key:value");
  return app.parse_line(argc, argv);
}

// "&label=...&filter=..." for each one given.
std::string scope_query(const std::vector<std::string>& labels,
                        const std::vector<std::string>& filters) {
  std::string query;
  for (const std::string& label : labels) query += "&label=" + percent_encode_segment(label);
  for (const std::string& filter : filters) query += "&filter=" + percent_encode_segment(filter);
  return query;
}

int run_bench_fill(const BenchFillArguments& args) {
  const std::size_t models = args.models;
  auto index = ModelIndex::open(args.db);
  if (!index) return std::fprintf(stderr, "reebdex: %s\n", index.error().message.c_str()), 1;
  // A new collection gets the settings given; an existing one must already have them, or the
  // copies would be analysed unlike the collection's other models.
  AnalysisOptions options;
  {
    CatalogOptions defaults;
    defaults.defaults = settings_with(args.settings);
    Catalog catalog(**index, defaults, analyse_at_once);
    auto opened = catalog.open_or_create_collection(args.collection, args.settings);
    if (!opened)
      return std::fprintf(stderr, "reebdex: %s (%s)\n", opened.error().message.c_str(),
                          opened.error().code.c_str()),
             1;
    options = opened->settings.analysis;
  }
  struct Source {
    std::string bytes;
    MeshFormat format;
    MeshAnalysis analysis;
  };
  std::vector<Source> sources;
  for (const std::string& path : args.meshes) {
    auto read = file_bytes(path);
    if (!read) return std::fprintf(stderr, "reebdex: %s\n", read.error().message.c_str()), 1;
    std::string bytes = std::move(*read);
    const MeshFormat format = mesh_format_from_name(path);
    auto a = analyse_mesh_bytes(bytes, format, options);
    if (a) sources.push_back({std::move(bytes), format, std::move(*a)});
  }
  if (sources.empty()) return std::fprintf(stderr, "reebdex: no mesh could be analysed\n"), 1;
  if (args.by_sql) {
    if (sources.size() > models) sources.resize(models);
    for (std::size_t s = 0; s < sources.size(); ++s) {
      const std::string id = "src-" + std::to_string(s);
      const ModelToStore model{
          id,           "copy", sources[s].bytes, sources[s].format, &sources[s].analysis,
          std::nullopt, false};
      if (auto put = (*index)->put_model(args.collection, model, true); !put)
        return std::fprintf(stderr, "reebdex: %s\n", put.error().message.c_str()), 1;
    }
    index->reset();  // the copies are made on the closed file
    for (std::size_t s = 0; s < sources.size(); ++s) {
      const std::size_t copies = models / sources.size() + (s < models % sources.size()) - 1;
      auto made = add_model_copies(args.db, args.collection, "src-" + std::to_string(s),
                                   int(copies), true, args.buckets);
      if (!made) return std::fprintf(stderr, "reebdex: %s\n", made.error().message.c_str()), 1;
    }
    std::printf("%zu models in %s/%s\n", models, args.db.c_str(), args.collection.c_str());
    return 0;
  }
  for (std::size_t i = 0; i < models; ++i) {
    const Source& s = sources[i % sources.size()];
    char id[32];
    std::snprintf(id, sizeof id, "copy-%06zu", i);
    // Each copy differs by a trailing comment, so content hashes differ as for real files.
    const std::string bytes = s.bytes + "\n# copy " + id + "\n";
    ModelToStore model{id, "copy", bytes, s.format, &s.analysis, std::nullopt, false};
    if (args.buckets > 0) {  // as add_model_copies does
      const std::string bucket = std::to_string(i % std::size_t(args.buckets));
      model.label += "-" + bucket;
      model.payload =
          *parse_payload("{\"bucket\":" + bucket + ",\"copy\":" + std::to_string(i) + "}");
    }
    auto put = (*index)->put_model(args.collection, model, true);
    if (!put) return std::fprintf(stderr, "reebdex: %s\n", put.error().message.c_str()), 1;
  }
  std::printf("%zu models in %s/%s\n", models, args.db.c_str(), args.collection.c_str());
  return 0;
}

int run_bench_http(const BenchHttpArguments& args) {
  const int port = args.port, clients = args.clients, requests = args.requests;
  const auto body = file_bytes(args.mesh);
  if (!body) return std::fprintf(stderr, "reebdex: %s\n", body.error().message.c_str()), 1;
  const std::string format = mesh_format_name(mesh_format_from_name(args.mesh));
  const std::string path = "/v1/collections/" + args.collection + "/search?k=10&format=" + format +
                           (args.mode == "partial" ? "&mode=partial" : "") +
                           scope_query(args.labels, args.filters);
  std::vector<double> latencies;
  std::mutex mutex;
  int errors = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto until = start + std::chrono::seconds(args.seconds);
  const auto more = [&](int done) {
    return args.seconds > 0 ? std::chrono::steady_clock::now() < until : done < requests / clients;
  };
  std::vector<std::thread> pool;
  for (int c = 0; c < clients; ++c)
    pool.emplace_back([&] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(60);
      for (int r = 0; more(r); ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        auto res = client.Post(path, *body, "application/octet-stream");
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        std::lock_guard<std::mutex> lock(mutex);
        if (!res || res->status != 200)
          ++errors;
        else
          latencies.push_back(ms);
      }
    });
  for (std::thread& t : pool) t.join();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("| %d | %zu | %.1f | %.1f | %.1f | %.1f | %d |\n", clients, latencies.size(),
              percentile(latencies, 0.5), percentile(latencies, 0.95), percentile(latencies, 0.99),
              latencies.size() / seconds, errors);
  return errors ? 1 : 0;
}

}  // namespace

int run_bench_fill_command(int argc, char** argv) {
  BenchFillArguments args;
  if (auto exit_code = parse_bench_fill_arguments(argc, argv, args)) return *exit_code;
  return run_bench_fill(args);
}

int run_bench_http_command(int argc, char** argv) {
  BenchHttpArguments args;
  if (auto exit_code = parse_bench_http_arguments(argc, argv, args)) return *exit_code;
  return run_bench_http(args);
}

}  // namespace reebdex
