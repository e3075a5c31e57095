// `reebdex bench-open MESH --db FILE --models N`: what opening an index of N models costs, and
// the share of it spent on the damage checks (docs/storage.md, Damage). The file is made once
// (MESH analysed and stored, then N - 1 copies of it by SQL: storage/model_copies.h) and reused;
// each run opens it for writing and read-only, as `serve` and `search` do. The checks alone are
// timed apart over the same N models, with SHA-256 for comparison. Then, on the index opened for
// writing: the resident memory its snapshot takes, and the latency of single writes (a put of a
// new model, its delete) into a collection of N models (docs/storage.md, Snapshot pages).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "api/resident_memory.h"
#include "core/pipeline/mesh_analysis.h"
#include "server/command_app.h"
#include "server/commands.h"
#include "server/latency_percentile.h"
#include "server/mesh_files.h"
#include "storage/model_check.h"
#include "storage/model_copies.h"
#include "storage/model_index.h"
#include "storage/sidecar_name.h"
#include "storage/snapshot_file.h"
#include "storage/stored_chart.h"

namespace reebdex {
namespace {

using Clock = std::chrono::steady_clock;

struct BenchOpenArguments {
  std::string mesh, db;
  int models = 10000, runs = 3, writes = 200;
};

std::optional<int> parse_bench_open_arguments(int argc, char** argv, BenchOpenArguments& args) {
  CommandApp app("bench-open", "The time to open an index of N models, and its checks' share.");
  add_required(app, "MESH", args.mesh, "", "the model copied");
  add_required(app, "--db", args.db, "FILE", "the index file (made if missing, then reused)");
  add_whole_number(app, "--models", args.models, 1, 10'000'000, "models in the index");
  add_whole_number(app, "--runs", args.runs, 1, 100, "openings timed, of each kind");
  add_whole_number(app, "--writes", args.writes, 1, 100000, "puts and deletes timed");
  return app.parse_line(argc, argv);
}

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

Result<bool> make_index(const BenchOpenArguments& args, const MeshAnalysis& analysis,
                        const std::string& bytes) {
  {
    auto index = ModelIndex::open(args.db);
    if (!index) return index.error();
    if (auto made = (*index)->create_collection("bench"); !made) return made.error();
    auto put = (*index)->put_model(
        "bench", {"copy", "copy", bytes, MeshFormat::off, &analysis, std::nullopt, false}, false);
    if (!put) return put.error();
  }
  return add_model_copies(args.db, "bench", "copy", args.models - 1);
}

// Median milliseconds of `runs` openings with `options`; the snapshot's model count in `models`.
Result<double> opening_ms(const BenchOpenArguments& args, const IndexOpenOptions& options,
                          std::size_t& models) {
  std::vector<double> ms;
  for (int run = 0; run < args.runs; ++run) {
    const auto start = Clock::now();
    auto index = ModelIndex::open(args.db, options);
    if (!index) return index.error();
    ms.push_back(ms_since(start));
    models = (*index)->snapshot()->find("bench")->models.size();
  }
  return percentile(ms, 0.5);
}

struct WriteCosts {
  double resident_mb = 0;  // taken by opening the index
  double put_median = 0, put_p99 = 0, delete_median = 0, delete_p99 = 0;  // ms
  // The alternative to loading from SQLite (storage/snapshot_file.h): its size, the median time
  // to read it back into the snapshot's pages.
  double binary_mb = 0, binary_read_ms = 0;
};

// The collection written as a snapshot file beside the index and read back `runs` times.
Result<bool> binary_costs(const BenchOpenArguments& args, const ModelIndex& index,
                          WriteCosts& costs) {
  // Bounded, as every name made beside an index (storage/sidecar_name.h).
  const std::filesystem::path db(args.db);
  const std::string path =
      (db.parent_path() / (sidecar_stem(db.filename().string()) + ".snapshot-file-bench")).string();
  auto bytes = write_snapshot_file(index.snapshot()->find("bench")->models, path);
  if (!bytes) return bytes.error();
  costs.binary_mb = double(*bytes) / 1e6;
  std::vector<double> ms;
  for (int run = 0; run < args.runs; ++run) {
    const auto start = Clock::now();
    auto read = read_snapshot_file(path);
    if (!read) return read.error();
    ms.push_back(ms_since(start));
  }
  std::filesystem::remove(path);
  costs.binary_read_ms = percentile(ms, 0.5);
  return true;
}

// Each write on its own (one transaction, one published snapshot), as a PUT makes it.
Result<WriteCosts> write_costs(const BenchOpenArguments& args, const MeshAnalysis& analysis,
                               const std::string& bytes) {
  WriteCosts costs;
  const std::size_t before = resident_memory_bytes();
  auto index = ModelIndex::open(args.db);
  if (!index) return index.error();
  costs.resident_mb = double(resident_memory_bytes() - before) / 1e6;
  std::vector<double> puts, deletes;
  for (int w = 0; w < args.writes; ++w) {
    // Ids spread over the collection's id order: "copy-0000001" .. sort among the copies.
    const std::string id = "copy-" + std::to_string(1000000 + w * 7919 % 999999) + "w";
    auto start = Clock::now();
    auto put = (*index)->put_model(
        "bench", {id, "w", bytes, MeshFormat::off, &analysis, std::nullopt, false}, false);
    if (!put) return put.error();
    puts.push_back(ms_since(start));
    start = Clock::now();
    if (auto gone = (*index)->delete_model("bench", id); !gone) return gone.error();
    deletes.push_back(ms_since(start));
  }
  costs.put_median = percentile(puts, 0.5);
  costs.put_p99 = percentile(puts, 0.99);
  costs.delete_median = percentile(deletes, 0.5);
  costs.delete_p99 = percentile(deletes, 0.99);
  if (auto measured = binary_costs(args, **index, costs); !measured) return measured.error();
  return costs;
}

}  // namespace

int run_bench_open_command(int argc, char** argv) {
  BenchOpenArguments args;
  if (auto exit_code = parse_bench_open_arguments(argc, argv, args)) return *exit_code;
  auto bytes = file_bytes(args.mesh);
  if (!bytes) return std::fprintf(stderr, "reebdex: %s\n", bytes.error().message.c_str()), 1;
  auto analysis = analyse_mesh_bytes(*bytes, mesh_format_from_name(args.mesh));
  if (!analysis) return std::fprintf(stderr, "reebdex: %s\n", analysis.error().message.c_str()), 1;
  if (!std::filesystem::exists(args.db))
    if (auto made = make_index(args, *analysis, *bytes); !made)
      return std::fprintf(stderr, "reebdex: %s\n", made.error().message.c_str()), 1;
  // First, while nothing freed is held by the allocator to flatter the resident size.
  auto writes = write_costs(args, *analysis, *bytes);
  if (!writes) return std::fprintf(stderr, "reebdex: %s\n", writes.error().message.c_str()), 1;
  std::size_t models = 0;
  IndexOpenOptions read_only;
  read_only.read_only = true;
  auto writer = opening_ms(args, {}, models);
  auto reader = writer ? opening_ms(args, read_only, models) : writer;
  if (!reader) return std::fprintf(stderr, "reebdex: %s\n", reader.error().message.c_str()), 1;

  const std::vector<StoredChart> charts = stored_charts(analysis->signature);
  auto start = Clock::now();
  std::uint32_t sink = 0;
  for (std::size_t m = 0; m < models; ++m)
    sink ^= model_checksum(1, "copy-0000001", "copy", charts, analysis->spectrum) +
            (implausible_values(charts) ? 1u : 0u);
  const double checks = ms_since(start);
  const std::string same_bytes(64 + charts.size() * (96 + 256) + 8 * analysis->spectrum.size(),
                               'x');
  start = Clock::now();
  for (std::size_t m = 0; m < models; ++m) sink ^= std::uint32_t(sha256_hex(same_bytes)[m % 64]);
  const double sha = ms_since(start);
  std::printf(
      "| models | file | open, writer | open, read-only | checks alone | SHA-256 instead |\n"
      "|---:|---:|---:|---:|---:|---:|\n"
      "| %zu | %.0f MB | %.0f ms | %.0f ms | %.0f ms (%.0f %%) | %.0f ms |%s\n",
      models, double(std::filesystem::file_size(args.db)) / 1e6, *writer, *reader, checks,
      100 * checks / *writer, sha, sink == 42 ? " " : "");
  std::printf(
      "\n| models | resident after open | per model | put, median (p99) | delete, median (p99) |\n"
      "|---:|---:|---:|---:|---:|\n"
      "| %zu | %.0f MB | %.2f KB | %.1f ms (%.1f) | %.1f ms (%.1f) |\n",
      models, writes->resident_mb, 1e3 * writes->resident_mb / double(models), writes->put_median,
      writes->put_p99, writes->delete_median, writes->delete_p99);
  std::printf(
      "\n| models | snapshot file | read back, median | open from SQLite, writer |\n"
      "|---:|---:|---:|---:|\n"
      "| %zu | %.0f MB | %.0f ms | %.0f ms |\n",
      models, writes->binary_mb, writes->binary_read_ms, *writer);
  return 0;
}

}  // namespace reebdex
