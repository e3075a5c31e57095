// `reebdex bench-soak`: a bounded load on a running daemon, as README's reliability figures and
// the soak test use it. Searchers post queries back to back; writers add models and delete their
// older ones, so the collection stays the same size and memory should stay flat; /metrics is read
// every second for the daemon's resident memory. Every answer is counted by status class.
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "api/json_text.h"
#include "core/reading/mesh_format.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/latency_percentile.h"
#include "server/mesh_files.h"

namespace reebdex {
namespace {

using Clock = std::chrono::steady_clock;

// What `reebdex bench-soak` was asked to load.
struct BenchSoakArguments {
  int port = 0;
  std::string collection;
  std::vector<std::string> meshes;  // queries and uploads
  double seconds = 60;
  int searchers = 16, writers = 2;
  int window = 10;  // each writer deletes the model it wrote this many writes before
  bool json = false;
};

struct Upload {
  std::string bytes;
  std::string format;
};

// The answers of one kind of request: latencies of the 2xx ones, counts by status class.
struct Tally {
  std::vector<double> ok_ms;
  int client_errors = 0, server_errors = 0, no_answer = 0;

  void add(const httplib::Result& r, double ms) {
    if (!r)
      ++no_answer;
    else if (r->status >= 500)
      ++server_errors;
    else if (r->status >= 400)
      ++client_errors;
    else
      ok_ms.push_back(ms);
  }
  int requests() const { return int(ok_ms.size()) + client_errors + server_errors + no_answer; }
  nlohmann::json json() const {
    return {{"requests", requests()},
            {"ok", ok_ms.size()},
            {"client_errors", client_errors},
            {"server_errors", server_errors},
            {"no_answer", no_answer},
            {"p50_ms", percentile(ok_ms, 0.5)},
            {"p99_ms", percentile(ok_ms, 0.99)},
            {"max_ms", percentile(ok_ms, 1)}};
  }
};

// The load's shared state: where to send, what, until when, and the tallies.
struct Soak {
  int port = 0;
  std::string collection;
  httplib::Headers headers;
  std::vector<Upload> uploads;
  Clock::time_point until;
  std::mutex mutex;
  Tally searches, writes, deletes;

  std::unique_ptr<httplib::Client> client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port);
    c->set_read_timeout(60, 0);
    c->set_write_timeout(60, 0);
    return c;
  }
  void record(Tally& tally, const httplib::Result& r, Clock::time_point t0) {
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    std::lock_guard lock(mutex);
    tally.add(r, ms);
  }
};

void search_loop(Soak& soak, std::size_t first) {
  auto client = soak.client();
  for (std::size_t i = first; Clock::now() < soak.until; ++i) {
    const Upload& u = soak.uploads[i % soak.uploads.size()];
    const auto t0 = Clock::now();
    auto r = client->Post("/v1/collections/" + soak.collection + "/search?k=10&format=" + u.format,
                          soak.headers, u.bytes, "application/octet-stream");
    soak.record(soak.searches, r, t0);
  }
}

// Adds soak-W-I models and deletes soak-W-(I-window), so the collection size stays bounded.
void write_loop(Soak& soak, int writer, int window) {
  auto client = soak.client();
  const std::string models = "/v1/collections/" + soak.collection + "/models";
  auto id = [&](int i) { return "soak-" + std::to_string(writer) + "-" + std::to_string(i); };
  for (int i = 0; Clock::now() < soak.until; ++i) {
    const Upload& u = soak.uploads[std::size_t(i + writer) % soak.uploads.size()];
    // A distinct trailing comment per copy, so that no two uploads share a content hash.
    const std::string bytes = u.bytes + "\n# " + id(i) + "\n";
    auto t0 = Clock::now();
    auto r = client->Put(models + "/" + id(i) + "?label=soak&format=" + u.format, soak.headers,
                         bytes, "application/octet-stream");
    soak.record(soak.writes, r, t0);
    if (i < window) continue;
    t0 = Clock::now();
    soak.record(soak.deletes, client->Delete(models + "/" + id(i - window), soak.headers), t0);
  }
}

// The daemon's resident memory in bytes from its /metrics, or 0.
double resident_bytes(const Soak& soak) {
  auto r = soak.client()->Get("/metrics", soak.headers);
  if (!r || r->status != 200) return 0;
  const std::string name = "\nprocess_resident_memory_bytes ";
  const auto at = r->body.find(name);
  return at == std::string::npos ? 0 : std::atof(r->body.c_str() + at + name.size());
}

void print_table(const Soak& soak, const std::vector<double>& memory, double seconds) {
  std::printf("| requests | count | 2xx | 4xx | 5xx | no answer | p50 ms | p99 ms | max ms |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const auto& [name, tally] : {std::pair<const char*, const Tally*>{"search", &soak.searches},
                                    {"add model", &soak.writes},
                                    {"delete model", &soak.deletes}})
    std::printf("| %s | %d | %zu | %d | %d | %d | %.1f | %.1f | %.1f |\n", name, tally->requests(),
                tally->ok_ms.size(), tally->client_errors, tally->server_errors, tally->no_answer,
                percentile(tally->ok_ms, 0.5), percentile(tally->ok_ms, 0.99),
                percentile(tally->ok_ms, 1));
  const double mb = 1 << 20;
  std::printf(
      "\n%.0f s; daemon resident memory: start %.1f MB, after a third %.1f MB, end %.1f MB, "
      "max %.1f MB\n",
      seconds, memory.front() / mb, memory[memory.size() / 3] / mb, memory.back() / mb,
      *std::max_element(memory.begin(), memory.end()) / mb);
}

std::optional<int> parse_bench_soak_arguments(int argc, char** argv, BenchSoakArguments& args) {
  CommandApp app("bench-soak",
                 "A bounded load of searches and writes on a running daemon, and its memory.\n"
                 "The admin key, if any, comes from REEBDEX_ADMIN_KEY.");
  add_required(app, "MESH", args.meshes, "", "the meshes searched and uploaded");
  add_whole_number(app, "--port", args.port, 1, 65535, "the daemon's port on 127.0.0.1")
      ->required()
      ->default_str("");
  add_required(app, "--collection", args.collection, "NAME", "the collection loaded");
  app.add_option("--seconds", args.seconds, "how long the load lasts")
      ->capture_default_str()
      ->check(positive_number())
      ->type_name("S");
  add_whole_number(app, "--searchers", args.searchers, 0, 10000, "clients searching");
  add_whole_number(app, "--writers", args.writers, 0, 10000, "clients adding and deleting models");
  add_whole_number(app, "--window", args.window, 1, 1'000'000,
                   "each writer deletes the model it wrote this many writes before");
  app.add_flag("--json", args.json, "print the tallies and the memory samples as JSON");
  return app.parse_line(argc, argv);
}

int run_bench_soak(const BenchSoakArguments& args) {
  Soak soak;
  soak.port = args.port;
  soak.collection = args.collection;
  const double seconds = args.seconds;
  const int searchers = args.searchers, writers = args.writers, window = args.window;
  if (const char* key = std::getenv("REEBDEX_ADMIN_KEY"))
    soak.headers = {{"Authorization", std::string("Bearer ") + key}};
  for (const std::string& path : args.meshes) {
    auto bytes = file_bytes(path);
    if (!bytes) return std::fprintf(stderr, "reebdex: %s\n", bytes.error().message.c_str()), 1;
    soak.uploads.push_back({std::move(*bytes), mesh_format_name(mesh_format_from_name(path))});
  }

  std::vector<double> memory = {resident_bytes(soak)};
  const auto start = Clock::now();
  soak.until = start + std::chrono::milliseconds(int(seconds * 1000));
  std::vector<std::thread> load;
  for (int s = 0; s < searchers; ++s)
    load.emplace_back(search_loop, std::ref(soak), std::size_t(s));
  for (int w = 0; w < writers; ++w) load.emplace_back(write_loop, std::ref(soak), w, window);
  while (Clock::now() < soak.until) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    memory.push_back(resident_bytes(soak));
  }
  for (std::thread& t : load) t.join();
  memory.push_back(resident_bytes(soak));
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();

  if (args.json) {
    const nlohmann::json out = {{"seconds", elapsed},
                                {"search", soak.searches.json()},
                                {"add_model", soak.writes.json()},
                                {"delete_model", soak.deletes.json()},
                                {"resident_bytes", memory}};
    std::printf("%s\n", json_text(out, 2).c_str());
  } else {
    print_table(soak, memory, elapsed);
  }
  const bool failed = soak.searches.server_errors + soak.writes.server_errors +
                          soak.deletes.server_errors + soak.searches.no_answer +
                          soak.writes.no_answer + soak.deletes.no_answer >
                      0;
  return failed ? 1 : 0;
}

}  // namespace

int run_bench_soak_command(int argc, char** argv) {
  BenchSoakArguments args;
  if (auto exit_code = parse_bench_soak_arguments(argc, argv, args)) return *exit_code;
  return run_bench_soak(args);
}

}  // namespace reebdex
