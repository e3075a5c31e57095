// The HTTP benchmarks of README: `reebdex bench-fill` builds a collection of N models from copies
// of real ones (analysed once), and `reebdex bench-http` measures end-to-end search latency
// (upload, analysis, ranking, answer) with C concurrent clients against a running daemon.
#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

#include "server/analysis_options.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "server/latency_percentile.h"
#include "server/mesh_files.h"
#include "storage/model_index.h"

namespace reebdex {
int run_bench_fill_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {});
  const auto db = line.value("db"), collection = line.value("collection");
  const auto models = std::size_t(line.number("models", 0));
  if (!db || !collection || models == 0 || line.positional().empty()) {
    std::fprintf(stderr, "usage: reebdex bench-fill --db FILE --collection NAME --models N MESH...\n");
    return 2;
  }
  auto index = ModelIndex::open(*db);
  if (!index) return std::fprintf(stderr, "reebdex: %s\n", index.error().message.c_str()), 1;
  if (!(*index)->collection(*collection)) (*index)->create_collection(*collection);
  struct Source {
    std::string bytes;
    MeshFormat format;
    MeshAnalysis analysis;
  };
  std::vector<Source> sources;
  for (const std::string& path : line.positional()) {
    auto read = file_bytes(path);
    if (!read) return std::fprintf(stderr, "reebdex: %s\n", read.error().message.c_str()), 1;
    std::string bytes = std::move(*read);
    const MeshFormat format = mesh_format_from_name(path);
    auto a = analyse_mesh_bytes(bytes, format, analysis_options(line));
    if (a) sources.push_back({std::move(bytes), format, std::move(*a)});
  }
  if (sources.empty()) return std::fprintf(stderr, "reebdex: no mesh could be analysed\n"), 1;
  for (std::size_t i = 0; i < models; ++i) {
    const Source& s = sources[i % sources.size()];
    char id[32];
    std::snprintf(id, sizeof id, "copy-%06zu", i);
    // Each copy differs by a trailing comment, so content hashes differ as for real files.
    const std::string bytes = s.bytes + "\n# copy " + id + "\n";
    auto put = (*index)->put_model(*collection, {id, "copy", bytes, s.format, &s.analysis}, true);
    if (!put) return std::fprintf(stderr, "reebdex: %s\n", put.error().message.c_str()), 1;
  }
  std::printf("%zu models in %s/%s\n", models, db->c_str(), collection->c_str());
  return 0;
}

int run_bench_http_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {});
  const auto port = int(line.number("port", 0));
  const auto collection = line.value("collection");
  if (port <= 0 || !collection || line.positional().size() != 1) {
    std::fprintf(stderr,
                 "usage: reebdex bench-http --port P --collection NAME [--clients C] [--requests N] MESH\n");
    return 2;
  }
  const int clients = std::max(1, int(line.number("clients", 1)));
  const int requests = std::max(1, int(line.number("requests", 50)));
  const auto body = file_bytes(line.positional()[0]);
  if (!body) return std::fprintf(stderr, "reebdex: %s\n", body.error().message.c_str()), 1;
  const std::string format = mesh_format_name(mesh_format_from_name(line.positional()[0]));
  const std::string path = "/v1/collections/" + *collection + "/search?k=10&format=" + format;
  std::vector<double> latencies;
  std::mutex mutex;
  int errors = 0;
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int c = 0; c < clients; ++c)
    pool.emplace_back([&] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(60);
      for (int r = 0; r < requests / clients; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        auto res = client.Post(path, *body, "application/octet-stream");
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard<std::mutex> lock(mutex);
        if (!res || res->status != 200) ++errors;
        else latencies.push_back(ms);
      }
    });
  for (std::thread& t : pool) t.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("| %d | %zu | %.1f | %.1f | %.1f | %.1f | %d |\n", clients, latencies.size(),
              percentile(latencies, 0.5), percentile(latencies, 0.95), percentile(latencies, 0.99),
              latencies.size() / seconds, errors);
  return errors ? 1 : 0;
}

}  // namespace reebdex
