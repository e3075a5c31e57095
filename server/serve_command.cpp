// `reebdex serve`: the daemon. Opens the index, loads its snapshot, serves the HTTP API of
// api/routes.h, and stops gracefully on SIGTERM or SIGINT (the requests being served finish, the
// database is closed, exit 0). Only wiring: everything the API does is in api/.
#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "api/auth.h"
#include "api/routes.h"
#include "api/snapshot_copies.h"
#include "server/analysis_options.h"
#include "server/command_line.h"
#include "server/commands.h"
#include "server/matching_options.h"
#include "storage/model_index.h"

namespace reebdex {
namespace {

const char* kServeUsage =
    "usage: reebdex serve --db FILE [--listen HOST:PORT] [--threads N]\n"
    "                     [--admin-key-file F] [--search-key-file F]\n"
    "                     [--max-body BYTES[k|m|g]] [--read-timeout S] [--write-timeout S]\n"
    "                     [--keep-alive-requests N] [--keep-alive-timeout S]\n"
    "                     [--max-analysis-seconds S]\n"
    "                     [--max-analyses N] [--ranking-threads N] [--max-vertices N]\n"
    "                     [--persistence F] [--feature-radius F] [matching options]\n"
    "                     [--web-root DIR] [--cors-origin ORIGIN[,ORIGIN...]]\n"
    "  --listen defaults to 127.0.0.1:8080; port 0 picks a free port. Keys also come from\n"
    "  REEBDEX_ADMIN_KEY and REEBDEX_SEARCH_KEY; without any key the API is open and the\n"
    "  daemon only listens on a loopback address. --threads (default 128) is how many\n"
    "  connections are served at once; analyses are capped by --max-analyses (default: cores)\n"
    "  and each stopped after --max-analysis-seconds (default 60; 0: never) with a 503.\n"
    "  --web-root is the built web page served at / (default: the folder web/ beside the\n"
    "  executable, where scripts/build puts it). --cors-origin names the origins of pages\n"
    "  elsewhere that may call the API from a browser (e.g. https://app.example.org); writes\n"
    "  from a page of any other origin are refused.\n";

struct ListenAddress {
  std::string host;
  int port = 0;
};

constexpr unsigned kDefaultWorkers = 128;

// The largest mesh the caps let in (2M vertices) takes 15-20 s alone on this project's 2-core
// VM and about twice that with another analysis beside it: 60 s lets every mesh under the caps
// finish on a busy machine, and still frees a core held by one that never would (README).
constexpr long kDefaultMaxAnalysisSeconds = 60;

// The folder web/ beside the running executable (build/web for build/reebdex).
std::string default_web_root() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string("web") : (exe.parent_path() / "web").string();
}

std::optional<ListenAddress> parse_listen(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) return std::nullopt;
  ListenAddress a;
  a.host = text.substr(0, colon);
  if (a.host.size() > 2 && a.host.front() == '[' && a.host.back() == ']')
    a.host = a.host.substr(1, a.host.size() - 2);
  const std::string port = text.substr(colon + 1);
  if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5)
    return std::nullopt;
  a.port = std::stoi(port);
  if (a.port > 65535) return std::nullopt;
  return a;
}

std::optional<std::size_t> parse_bytes(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::size_t multiplier = 1;
  std::string digits = text;
  switch (std::tolower(static_cast<unsigned char>(text.back()))) {
    case 'k':
      multiplier = std::size_t(1) << 10;
      break;
    case 'm':
      multiplier = std::size_t(1) << 20;
      break;
    case 'g':
      multiplier = std::size_t(1) << 30;
      break;
    default:
      break;
  }
  if (multiplier != 1) digits.pop_back();
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
      digits.size() > 12)
    return std::nullopt;
  return std::stoull(digits) * multiplier;
}

std::optional<long> positive_integer(const CommandLine& line, const std::string& flag,
                                     long fallback, std::string* problem) {
  const auto v = line.value(flag);
  if (!v) return fallback;
  if (v->empty() || v->find_first_not_of("0123456789") != std::string::npos || v->size() > 9 ||
      std::stol(*v) < 1) {
    *problem = "--" + flag + " must be a positive integer";
    return std::nullopt;
  }
  return std::stol(*v);
}

// Like positive_integer, with 0 allowed (no limit).
std::optional<long> non_negative_integer(const CommandLine& line, const std::string& flag,
                                         long fallback, std::string* problem) {
  const auto v = line.value(flag);
  if (v && *v == "0") return 0;
  const auto value = positive_integer(line, flag, fallback, problem);
  if (!value) *problem = "--" + flag + " must be a whole number of seconds (0: no limit)";
  return value;
}

// A key from its file flag, or else from the environment; empty when neither is set.
Result<std::string> key_from(const CommandLine& line, const char* flag, const char* variable) {
  if (auto file = line.value(flag)) return read_key_file(*file);
  const char* env = std::getenv(variable);
  if (!env) return std::string();
  std::string key = env;
  while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
  while (!key.empty() && std::isspace(static_cast<unsigned char>(key.front()))) key.erase(0, 1);
  if (auto problem = check_key(key, variable)) return *problem;
  return key;
}

void log_line(const std::string& line) {
  std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace

int run_serve_command(int argc, char** argv) {
  const CommandLine line(argc, argv, 2, {"no-area-weight", "normalise", "split-disks"});
  const auto db = line.value("db");
  if (!line.problem().empty() || !line.positional().empty() || !db) {
    if (!line.problem().empty())
      std::fprintf(stderr, "reebdex serve: %s\n", line.problem().c_str());
    std::fputs(kServeUsage, stderr);
    return 2;
  }
  auto usage_error = [](const std::string& message) {
    std::fprintf(stderr, "reebdex serve: %s\n%s", message.c_str(), kServeUsage);
    return 2;
  };
  const auto listen = parse_listen(line.value("listen").value_or("127.0.0.1:8080"));
  if (!listen) return usage_error("--listen must be HOST:PORT (e.g. 127.0.0.1:8080, [::1]:0)");
  std::string problem;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  // cpp-httplib gives each connection a worker until it closes, and an idle or slow client
  // holds one for up to a timeout per read: workers are cheap (analyses are capped apart, by
  // --max-analyses), so keep many, and a few held connections cannot stall the daemon.
  const auto threads = positive_integer(line, "threads", kDefaultWorkers, &problem);
  const auto read_timeout = positive_integer(line, "read-timeout", 10, &problem);
  const auto write_timeout = positive_integer(line, "write-timeout", 10, &problem);
  const auto keep_alive_requests = positive_integer(line, "keep-alive-requests", 1, &problem);
  const auto keep_alive_timeout = positive_integer(line, "keep-alive-timeout", 2, &problem);
  const auto max_analyses = positive_integer(line, "max-analyses", cores, &problem);
  const auto ranking_threads = positive_integer(line, "ranking-threads", cores, &problem);
  const auto max_analysis_seconds =
      non_negative_integer(line, "max-analysis-seconds", kDefaultMaxAnalysisSeconds, &problem);
  if (!problem.empty()) return usage_error(problem);
  std::optional<std::size_t> max_body = std::size_t(64) << 20;
  if (auto text = line.value("max-body")) max_body = parse_bytes(*text);
  if (!max_body || *max_body == 0)
    return usage_error("--max-body must be a byte count, optionally with k, m or g");
  const Result<ModelDistanceOptions> distance = matching_options(line);
  if (!distance) return usage_error(distance.error().message);

  const Result<std::string> admin_key = key_from(line, "admin-key-file", "REEBDEX_ADMIN_KEY");
  const Result<std::string> search_key = key_from(line, "search-key-file", "REEBDEX_SEARCH_KEY");
  for (const auto* key : {&admin_key, &search_key})
    if (!*key) return usage_error(key->error().message);
  const ApiKeys keys(*admin_key, *search_key);
  if (!keys.any()) {
    if (!is_loopback_address(listen->host))
      return usage_error(
          "no admin or search key is configured, so the API would be open to "
          "anyone: refusing to listen on " +
          listen->host + " (use a loopback address, or give keys)");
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

  auto index = ModelIndex::open(*db);
  if (!index) {
    std::fprintf(stderr, "reebdex serve: cannot open %s: %s (%s)\n", db->c_str(),
                 index.error().message.c_str(), index.error().code.c_str());
    return 1;
  }
  // Only now, with the index's lock held: no other daemon can be writing a copy of it.
  if (const std::size_t stale = remove_stale_snapshot_copies(*db))
    std::fprintf(stderr, "reebdex serve: removed %zu snapshot copies left by a daemon that died\n",
                 stale);

  ApiContext context(**index, *db, int(*max_analyses));
  context.catalog.options.defaults.analysis = analysis_options(line);
  context.catalog.options.defaults.distance = *distance;
  context.catalog.options.ranking_threads = int(*ranking_threads);
  context.catalog.options.reindex_threads = int(*max_analyses);
  context.max_analysis_seconds = double(*max_analysis_seconds);
  context.limits.body.max_bytes = *max_body;
  context.keys = keys;
  context.log = log_line;
  context.web_root = line.value("web-root").value_or(default_web_root());
  context.origins.loopback_hosts_only = !keys.any();
  context.client_gone = serving_client_gone;  // api/http_server: the connection being served
  if (auto origins = line.value("cors-origin")) {
    std::size_t at = 0;
    while (at <= origins->size()) {
      const std::size_t comma = std::min(origins->find(',', at), origins->size());
      const std::string origin = origins->substr(at, comma - at);
      if (!is_origin_text(origin))
        return usage_error("--cors-origin: '" + origin +
                           "' is not an origin (scheme://host[:port], no path)");
      context.origins.cors_origins.push_back(origin);
      at = comma + 1;
    }
  }

  HttpServer server;
  const std::size_t pool = std::size_t(*threads);
  server.new_task_queue = [pool] { return new httplib::ThreadPool(pool); };
  server.set_read_timeout(*read_timeout, 0);
  server.set_write_timeout(*write_timeout, 0);
  server.set_keep_alive_max_count(std::size_t(*keep_alive_requests));
  server.set_keep_alive_timeout(*keep_alive_timeout);
  install_routes(server, context);
  install_head_checks(server, context);

  int port = listen->port;
  const bool bound = port == 0 ? (port = server.bind_to_any_port(listen->host)) > 0
                               : server.bind_to_port(listen->host, port);
  if (!bound) {
    std::fprintf(stderr, "reebdex serve: cannot listen on %s:%d\n", listen->host.c_str(),
                 listen->port);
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
  for (const auto& c : snapshot->collections) models += c->ids.size();
  std::fprintf(stderr,
               "reebdex serve: %s: %zu collections, %zu models; %zu threads, body limit %zu "
               "bytes, keys: admin %s, search %s\n",
               db->c_str(), snapshot->collections.size(), models, pool, *max_body,
               keys.has_admin() ? "yes" : "no", keys.has_search() ? "yes" : "no");
  const std::string shown_host =
      listen->host.find(':') != std::string::npos ? "[" + listen->host + "]" : listen->host;
  std::printf("listening on %s:%d\n", shown_host.c_str(), port);
  std::fflush(stdout);

  context.ready = true;
  const bool listened = server.listen_after_bind();
  serving_ended = true;
  pthread_kill(watcher.native_handle(), SIGUSR1);
  watcher.join();
  context.ready = false;
  index->reset();  // closes the database (checkpointing its WAL)
  if (stop_signal.load() != 0) {
    log_line("reebdex serve: stopped");
    return 0;
  }
  std::fprintf(stderr, "reebdex serve: the server stopped unexpectedly%s\n",
               listened ? "" : " (listen failed)");
  return 1;
}

}  // namespace reebdex
