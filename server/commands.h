// The subcommands of the `reebdex` executable; each returns the process exit code.
#pragma once

namespace reebdex {

int run_signature_command(int argc, char** argv);
int run_bench_command(int argc, char** argv);
int run_chart_stats_command(int argc, char** argv);
int run_eval_command(int argc, char** argv);
int run_bench_ranking_command(int argc, char** argv);
int run_serve_command(int argc, char** argv);
int run_index_command(int argc, char** argv);
int run_search_command(int argc, char** argv);
int run_collections_command(int argc, char** argv);
int run_models_command(int argc, char** argv);
int run_reindex_command(int argc, char** argv);
int run_restore_command(int argc, char** argv);
int run_bench_fill_command(int argc, char** argv);
int run_bench_http_command(int argc, char** argv);
int run_bench_soak_command(int argc, char** argv);
int run_bench_open_command(int argc, char** argv);
int run_cut_parts_command(int argc, char** argv);

}  // namespace reebdex
