// What `reebdex serve` is asked on its command line, and its parsing (CLI11, as every command):
// kept apart from the daemon's wiring in serve_command.cpp.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/pipeline/collection_settings.h"

namespace reebdex {

struct ListenAddress {
  std::string host;  // without the brackets of an IPv6 address
  int port = 0;      // 0: any free port
};

struct ServeArguments {
  std::string db;
  ListenAddress listen{"127.0.0.1", 8080};
  // cpp-httplib gives each connection a worker until it closes, and an idle or slow client
  // holds one for up to a timeout per read: workers are cheap (analyses are capped apart, by
  // max_analyses), so keep many, and a few held connections cannot stall the daemon.
  long threads = 128;
  long read_timeout = 10, write_timeout = 10;  // seconds
  long keep_alive_requests = 1, keep_alive_timeout = 2;
  // Of the threads, the most that requests without a key (on a daemon with keys) hold at once;
  // 0: threads / 8, at least 2. Past it they are answered 503 at once.
  long unauthenticated_threads = 0;
  // Bodies both ways (requests read, answers written) must average this many bytes a second
  // once the read (write) timeout has passed: a real uplink far exceeds it, a trickle is cut.
  std::size_t min_body_rate = std::size_t(10) << 10;
  long max_analyses = 0, ranking_threads = 0;  // set to the core count by the parser
  // Searches at once and waiting for a place (catalog/search_admission.h); 0 running: the cores.
  long max_searches = 0, max_queued_searches = 64;
  // The largest mesh the caps let in (2M vertices) takes 15-20 s alone on this project's 2-core
  // VM and about twice that with another analysis beside it: 60 s lets every mesh under the caps
  // finish on a busy machine, and still frees a core held by one that never would (README).
  long max_analysis_seconds = 60;  // 0: never stopped
  std::size_t max_body = std::size_t(64) << 20;
  std::string admin_key_file, search_key_file;  // empty: the key comes from the environment
  std::string web_root;                         // the parser's default: web/ beside the binary
  std::vector<std::string> cors_origins;
  SettingTexts settings;        // the defaults of the collections the daemon creates
  bool accept_wal = false;      // IndexOpenOptions::accept_wal
  bool charts_on_heap = false;  // IndexOpenOptions::charts_on_heap
  bool no_companion = false;    // IndexOpenOptions::no_companion
  // Seconds without a write before a stale charts companion is written again: long enough that
  // a bulk import is not followed by a rewrite after each of its pauses.
  long companion_quiet = 600;
};

// nullopt when the line parsed into `args`; otherwise the exit code (help or error printed).
std::optional<int> parse_serve_arguments(int argc, char** argv, ServeArguments& args);

}  // namespace reebdex
