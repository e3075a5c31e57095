#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

#include "server/commands.h"

namespace {

// Every command, in the order `reebdex --help` lists them; each has its own --help.
struct Command {
  const char* name;
  const char* summary;
  int (*run)(int argc, char** argv);
};

const Command kCommands[] = {
    {"index", "analyse and store meshes (folders recursively), skipping unchanged files",
     reebdex::run_index_command},
    {"search", "the most similar models of a collection to a mesh", reebdex::run_search_command},
    {"collections", "the collections of an index", reebdex::run_collections_command},
    {"models", "a page of a collection's models", reebdex::run_models_command},
    {"reindex", "recompute every signature from the stored meshes, optionally with new settings",
     reebdex::run_reindex_command},
    {"restore", "replace an index file by a snapshot, moving the old file and its WAL aside",
     reebdex::run_restore_command},
    {"signature", "Reeb charts and stretching signatures of one mesh",
     reebdex::run_signature_command},
    {"bench", "per-stage timings (median over runs) of the signature pipeline",
     reebdex::run_bench_command},
    {"chart-stats", "feature points and charts per class, and their stability across poses",
     reebdex::run_chart_stats_command},
    {"cut-parts", "open parts cut out of labelled meshes, the partial benchmark's queries",
     reebdex::run_cut_parts_command},
    {"eval", "leave-one-out NN, tiers, E-measure and DCG on a labelled set",
     reebdex::run_eval_command},
    {"bench-ranking", "ranking time against 106, 1,000 and 10,000 models",
     reebdex::run_bench_ranking_command},
    {"bench-fill", "a collection of N copies of real models, for the HTTP benchmarks",
     reebdex::run_bench_fill_command},
    {"bench-http", "end-to-end search latency against a running daemon",
     reebdex::run_bench_http_command},
    {"bench-soak", "a bounded load of searches and writes on a running daemon",
     reebdex::run_bench_soak_command},
    {"bench-open", "the time to open an index of N models, and its damage checks' share",
     reebdex::run_bench_open_command},
    {"serve", "the HTTP daemon", reebdex::run_serve_command},
};

void print_usage(FILE* out) {
  std::fputs("usage: reebdex COMMAND [FLAGS...]\n\ncommands:\n", out);
  for (const Command& c : kCommands) std::fprintf(out, "  %-14s %s\n", c.name, c.summary);
  std::fputs("\n'reebdex COMMAND --help' lists a command's flags with their defaults.\n", out);
}

}  // namespace

int main(int argc, char** argv) {
  // Keep freed memory in the heap instead of returning it to the system: every stage allocates
  // arrays of mesh size, and on this kind of VM each fresh page costs about 10 us to fault in,
  // which doubled the pipeline's time.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  // With the daemon's many workers glibc would grow an arena per busy thread (up to 8 per core)
  // and each keeps its peak: under a soak that was 226 MB against 88 MB with one per core.
  mallopt(M_ARENA_MAX, int(std::max(2u, std::thread::hardware_concurrency())));
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string command = argv[1];
  for (const Command& c : kCommands)
    if (command == c.name) return c.run(argc, argv);
  if (command == "--help" || command == "-h" || command == "help") {
    print_usage(stdout);
    return 0;
  }
  std::fprintf(stderr, "reebdex: unknown command '%s'\n", command.c_str());
  print_usage(stderr);
  return 2;
}
