// `reebdex serve`: the daemon. Opens the index, loads its snapshot, serves the HTTP API of
// api/routes.h, and stops gracefully on SIGTERM or SIGINT (the requests being served finish, the
// database is closed, exit 0). Only wiring: everything the API does is in api/.
#include <malloc.h>
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "api/auth.h"
#include "api/routes.h"
#include "api/snapshot_copies.h"
#include "core/reading/reader_location.h"
#include "server/commands.h"
#include "server/opening_report.h"
#include "server/serve_arguments.h"
#include "server/setting_flags.h"
#include "storage/model_index.h"

namespace reebdex {
namespace {

void log_line(const std::string& line) {
  std::fprintf(stderr, "%s\n", line.c_str());
}

// Refusals found once the line parsed (keys, an open API off loopback): usage errors too.
int usage_error(const std::string& message) {
  std::fprintf(stderr, "reebdex serve: %s\nsee 'reebdex serve --help' for its flags\n",
               message.c_str());
  return 2;
}

// The charts companion (storage/chart_companion.h), written once the daemon serves and again
// once writes have made it stale and then stopped for `quiet`, at a lower priority than
// searches: the next start reads it instead of every chart row.
void keep_companion(ModelIndex& index, std::chrono::seconds quiet, const std::atomic<bool>& stop) {
  setpriority(PRIO_PROCESS, pid_t(syscall(SYS_gettid)), 10);
  for (bool first = true; !stop.load(); first = false) {
    if (!first) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      if (!index.companion_due(quiet)) continue;
    }
    const auto start = std::chrono::steady_clock::now();
    Result<std::size_t> written = index.write_companion(stop);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (written && *written > 0)
      log_line("reebdex serve: wrote the charts companion (" + std::to_string(*written >> 20) +
               " MiB in " + std::to_string(int(seconds + 0.5)) + " s): the next start reads it");
    else if (written && first && index.loaded_from_companion())
      log_line("reebdex serve: the charts companion is current");
    else if (!written && written.error().code != "cancelled")
      log_line("reebdex serve: the charts companion was not written: " + written.error().message);
  }
}

int run_serve(const ServeArguments& args) {
  const ListenAddress& listen = args.listen;
  const Result<std::string> admin_key = key_from(args.admin_key_file, "REEBDEX_ADMIN_KEY");
  const Result<std::string> search_key = key_from(args.search_key_file, "REEBDEX_SEARCH_KEY");
  for (const auto* key : {&admin_key, &search_key})
    if (!*key) return usage_error(key->error().message);
  const ApiKeys keys(*admin_key, *search_key);
  // Every upload of an asset format would fail without it: said once, before serving anything.
  if (const Result<std::string> reader = find_reader(); !reader) {
    std::fprintf(stderr, "reebdex serve: %s\n", reader.error().message.c_str());
    return 1;
  }
  if (!keys.any()) {
    if (!is_loopback_address(listen.host))
      return usage_error(
          "no admin or search key is configured, so the API would be open to "
          "anyone: refusing to listen on " +
          listen.host + " (use a loopback address, or give keys)");
    std::fprintf(stderr,
                 "reebdex serve: warning: no keys configured (--admin-key-file, "
                 "--search-key-file, REEBDEX_ADMIN_KEY, REEBDEX_SEARCH_KEY): the API is open to "
                 "every local user; listening on loopback only\n");
  }

  // SIGTERM and SIGINT are taken by a watcher thread through sigwait(), never by a handler:
  // block them before any thread starts, so that every thread inherits the mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGUSR1);  // internal: wakes the watcher when serving ends otherwise
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);

  IndexOpenOptions opening;
  opening.read_only_if_unwritable = true;
  opening.accept_wal = args.accept_wal;
  opening.charts_on_heap = args.charts_on_heap;
  opening.no_companion = args.no_companion;
  auto index = ModelIndex::open(args.db, opening);
  if (!index) {
    std::fprintf(stderr, "reebdex serve: cannot open %s: %s (%s)\n", args.db.c_str(),
                 index.error().message.c_str(), index.error().code.c_str());
    return 1;
  }
  report_opening(**index, args.db, "serve");
  // The load's batches were freed, but main() has glibc keep up to 1 GiB of free heap: given back
  // once, since nothing that large is allocated again until a large analysis (which trims too).
  malloc_trim(0);
  // Only now, with the index's lock held: no other daemon can be writing a copy of it.
  if (!(*index)->read_only())
    if (const std::size_t stale = remove_stale_snapshot_copies(args.db))
      std::fprintf(
          stderr, "reebdex serve: removed %zu snapshot copies left by a daemon that died\n", stale);

  ApiContext context(**index, args.db, int(args.max_analyses));
  // The defaults of collections created from now on; each collection keeps its own.
  context.catalog.options.defaults = settings_with(args.settings);
  context.catalog.options.searches = {int(args.ranking_threads), int(args.max_searches),
                                      int(args.max_queued_searches)};
  context.catalog.options.reindex_threads = int(args.max_analyses);
  context.max_analysis_seconds = double(args.max_analysis_seconds);
  context.limits.body.max_bytes = args.max_body;
  context.keys = keys;
  context.log = log_line;
  context.web_root = args.web_root;
  context.origins.loopback_hosts_only = !keys.any();
  context.client_gone = serving_client_gone;  // api/http_server: the connection being served
  context.body_too_slow = serving_body_too_slow;
  context.origins.cors_origins = args.cors_origins;

  HttpServer server;
  const std::size_t pool = std::size_t(args.threads);
  server.serving.workers = pool;
  server.serving.unauthenticated_workers = std::size_t(args.unauthenticated_threads);
  server.serving.min_bytes_per_second = args.min_body_rate;
  server.set_read_timeout(args.read_timeout, 0);
  server.set_write_timeout(args.write_timeout, 0);
  server.set_keep_alive_max_count(std::size_t(args.keep_alive_requests));
  server.set_keep_alive_timeout(args.keep_alive_timeout);
  install_routes(server, context);
  install_head_checks(server, context);

  int port = listen.port;
  const bool bound = port == 0 ? (port = server.bind_to_any_port(listen.host)) > 0
                               : server.bind_to_port(listen.host, port);
  if (!bound) {
    std::fprintf(stderr, "reebdex serve: cannot listen on %s:%d\n", listen.host.c_str(),
                 listen.port);
    return 1;
  }

  std::atomic<bool> serving_ended{false};
  std::atomic<int> stop_signal{0};
  std::thread watcher([&] {
    int signal_number = 0;
    while (sigwait(&stop_signals, &signal_number) == 0 && signal_number == SIGUSR1 &&
           !serving_ended.load()) {
    }
    if (serving_ended.load()) return;
    stop_signal = signal_number;
    context.ready = false;
    log_line(std::string("reebdex serve: ") + (signal_number == SIGINT ? "SIGINT" : "SIGTERM") +
             ", stopping: finishing requests in flight");
    // stop() only acts on a running server: wait until listening has begun (a signal may come
    // between bind and listen) or has ended.
    while (!server.is_running() && !serving_ended.load())
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (!serving_ended.load()) server.stop();
  });

  const auto snapshot = context.index.snapshot();
  std::size_t models = 0;
  for (const auto& c : snapshot->collections) models += c->models.size();
  std::fprintf(stderr,
               "reebdex serve: %s: %zu collections, %zu models; %zu threads, body limit %zu "
               "bytes, keys: admin %s, search %s\n",
               args.db.c_str(), snapshot->collections.size(), models, pool, args.max_body,
               keys.has_admin() ? "yes" : "no", keys.has_search() ? "yes" : "no");
  const std::string shown_host =
      listen.host.find(':') != std::string::npos ? "[" + listen.host + "]" : listen.host;
  std::printf("listening on %s:%d\n", shown_host.c_str(), port);
  std::fflush(stdout);

  context.ready = true;
  std::atomic<bool> companion_stop{false};
  std::thread companion(
      [&] { keep_companion(**index, std::chrono::seconds(args.companion_quiet), companion_stop); });
  const bool listened = server.listen_after_bind();
  serving_ended = true;
  companion_stop = true;
  pthread_kill(watcher.native_handle(), SIGUSR1);
  watcher.join();
  companion.join();
  context.ready = false;
  context.imports->stop();  // the meshes in flight are stored; the rest of each import is not
  index->reset();           // closes the database (checkpointing its WAL)
  if (stop_signal.load() != 0) {
    log_line("reebdex serve: stopped");
    return 0;
  }
  std::fprintf(stderr, "reebdex serve: the server stopped unexpectedly%s\n",
               listened ? "" : " (listen failed)");
  return 1;
}

}  // namespace

int run_serve_command(int argc, char** argv) {
  ServeArguments args;
  if (auto exit_code = parse_serve_arguments(argc, argv, args)) return *exit_code;
  return run_serve(args);
}

}  // namespace reebdex
