#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

#include "server/commands.h"

namespace {

const char* kUsage =
    "usage: reebdex COMMAND ...\n"
    "  index --db FILE --collection NAME [--labels CSV] [--threads N] PATH...\n"
    "                 analyse and store meshes (folders recursively), skipping unchanged files\n"
    "  search --db FILE --collection NAME [-k N] [--json] MESH\n"
    "                 the most similar models of a collection\n"
    "  collections --db FILE | models --db FILE --collection NAME [--offset N] [--limit N]\n"
    "  reindex --db FILE   recompute every signature from the stored meshes\n"
    "  signature MESH [--json] [--segmentation OUT.ply] [--persistence F] [--feature-radius F]\n"
    "                 [--max-vertices N]   Reeb charts and stretching signatures of one mesh\n"
    "  bench [--runs N] [--subdivide K] MESH...\n"
    "                 per-stage timings (median over runs) of the signature pipeline\n"
    "  chart-stats DIR --labels labels.csv [--persistence a,b,...]\n"
    "                 feature points and charts per class, and their stability across poses\n"
    "  eval DIR --labels labels.csv [--method rcu|hba|d2|all] [--matrix OUT.csv]\n"
    "                 [--plot pr.svg] [--json] [--threads N] [matching options]\n"
    "                 leave-one-out NN, tiers, E-measure and DCG on a labelled set\n"
    "  bench-ranking DIR [--runs N]\n"
    "                 ranking time against 106, 1,000 and 10,000 models\n"
    "  bench-fill | bench-http | bench-soak   HTTP benchmarks against a running daemon (README)\n"
    "  serve --db FILE [--listen HOST:PORT] [--threads N] [--admin-key-file F]\n"
    "                 [--search-key-file F] [--max-body BYTES]   the HTTP daemon\n";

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
    std::fputs(kUsage, stderr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "signature") return reebdex::run_signature_command(argc, argv);
  if (command == "bench") return reebdex::run_bench_command(argc, argv);
  if (command == "chart-stats") return reebdex::run_chart_stats_command(argc, argv);
  if (command == "eval") return reebdex::run_eval_command(argc, argv);
  if (command == "bench-ranking") return reebdex::run_bench_ranking_command(argc, argv);
  if (command == "serve") return reebdex::run_serve_command(argc, argv);
  if (command == "index") return reebdex::run_index_command(argc, argv);
  if (command == "search") return reebdex::run_search_command(argc, argv);
  if (command == "collections") return reebdex::run_collections_command(argc, argv);
  if (command == "models") return reebdex::run_models_command(argc, argv);
  if (command == "reindex") return reebdex::run_reindex_command(argc, argv);
  if (command == "bench-fill") return reebdex::run_bench_fill_command(argc, argv);
  if (command == "bench-http") return reebdex::run_bench_http_command(argc, argv);
  if (command == "bench-soak") return reebdex::run_bench_soak_command(argc, argv);
  if (command == "--help" || command == "-h" || command == "help") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  std::fprintf(stderr, "reebdex: unknown command '%s'\n%s", command.c_str(), kUsage);
  return 2;
}
