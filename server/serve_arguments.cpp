#include "server/serve_arguments.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <thread>

#include "api/origin_policy.h"
#include "server/command_app.h"
#include "server/setting_flags.h"

namespace reebdex {
namespace {

constexpr long kMaxCount = 999'999'999;  // the old parser's nine digits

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

// "64m" -> 67108864; nullopt for anything but digits with an optional k, m or g, and for 0.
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
  const std::size_t bytes = std::stoull(digits) * multiplier;
  if (bytes == 0) return std::nullopt;
  return bytes;
}

// "https://a.example,http://b.example:8000" -> its origins; nullopt if one is not an origin.
std::optional<std::vector<std::string>> parse_origins(const std::string& text) {
  std::vector<std::string> origins;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string origin = text.substr(at, comma - at);
    if (!is_origin_text(origin)) return std::nullopt;
    origins.push_back(origin);
    at = comma + 1;
  }
  return origins;
}

const char* kServeNotes =
    "Keys also come from REEBDEX_ADMIN_KEY and REEBDEX_SEARCH_KEY; without any key the API is\n"
    "open and the daemon only listens on a loopback address. Port 0 picks a free port. Analyses\n"
    "are capped by --max-analyses and each stopped after --max-analysis-seconds with a 503.\n"
    "Searches are capped by --max-searches and share --ranking-threads; past\n"
    "--max-queued-searches waiting, a search is answered 503 overloaded.\n"
    "Requests without a key hold at most --unauthenticated-threads; a body arriving slower than\n"
    "--min-body-rate after --read-timeout is answered 408.\n"
    "--cors-origin names the origins of pages elsewhere that may call the API from a browser\n"
    "(e.g. https://app.example.org); writes from a page of any other origin are refused.\n"
    "The settings are those of the collections the daemon creates.";

}  // namespace

std::optional<int> parse_serve_arguments(int argc, char** argv, ServeArguments& args) {
  const long cores = long(std::max(1u, std::thread::hardware_concurrency()));
  args.max_analyses = args.ranking_threads = cores;
  args.web_root = default_web_root();
  CommandApp app("serve", "The HTTP daemon: the API of README over an index file.");
  app.footer(kServeNotes);
  add_required(app, "--db", args.db, "FILE", "the index file (created if missing)");
  std::string listen = "127.0.0.1:8080", max_body = "64m", min_body_rate = "10k", origins;
  app.add_option("--listen", listen, "the address to listen on")
      ->capture_default_str()
      ->type_name("HOST:PORT")
      ->check(accepting([](const std::string& t) { return bool(parse_listen(t)); },
                        "HOST:PORT (e.g. 127.0.0.1:8080, [::1]:0)"));
  add_whole_number(app, "--threads", args.threads, 1, 100'000, "connections served at once");
  add_whole_number(app, "--read-timeout", args.read_timeout, 1, kMaxCount,
                   "seconds a connection may wait for a request's next bytes");
  add_whole_number(app, "--write-timeout", args.write_timeout, 1, kMaxCount,
                   "seconds an answer may wait for the client to read");
  add_whole_number(app, "--unauthenticated-threads", args.unauthenticated_threads, 0, 100'000,
                   "of the threads, those requests without a key may hold (0: threads/8, >= 2)");
  add_whole_number(app, "--keep-alive-requests", args.keep_alive_requests, 1, kMaxCount,
                   "requests served on one connection");
  add_whole_number(app, "--keep-alive-timeout", args.keep_alive_timeout, 1, kMaxCount,
                   "seconds an idle connection is kept");
  add_whole_number(app, "--max-analyses", args.max_analyses, 1, 10'000,
                   "analyses run at once (default: the cores)");
  add_whole_number(
      app, "--ranking-threads", args.ranking_threads, 1, 1024,
      "threads the searches running share, all to a search alone (default: the cores)");
  add_whole_number(app, "--max-searches", args.max_searches, 0, 10'000,
                   "searches run at once, analysis and ranking (0: the cores)");
  add_whole_number(app, "--max-queued-searches", args.max_queued_searches, 0, 100'000,
                   "searches waiting for a place; past that 503 overloaded");
  add_whole_number(app, "--max-analysis-seconds", args.max_analysis_seconds, 0, kMaxCount,
                   "an analysis running longer is stopped with a 503 (0: never)");
  add_whole_number(app, "--charts-companion-after", args.companion_quiet, 1, kMaxCount,
                   "seconds without a write before a stale charts companion is written again");
  app.add_option("--max-body", max_body, "the largest request body")
      ->capture_default_str()
      ->type_name("BYTES[k|m|g]")
      ->check(accepting([](const std::string& t) { return bool(parse_bytes(t)); },
                        "a byte count above 0, optionally with k, m or g"));
  app.add_option("--min-body-rate", min_body_rate,
                 "bytes a second a body (sent or received) must average after the timeout")
      ->capture_default_str()
      ->type_name("BYTES[k|m|g]")
      ->check(accepting([](const std::string& t) { return bool(parse_bytes(t)); },
                        "a byte count above 0, optionally with k, m or g"));
  app.add_option("--admin-key-file", args.admin_key_file, "the key for writes and reads")
      ->type_name("F");
  app.add_option("--search-key-file", args.search_key_file, "the key for reads")->type_name("F");
  app.add_option("--web-root", args.web_root, "the built web page served at /")
      ->capture_default_str()
      ->type_name("DIR");
  app.add_option("--cors-origin", origins, "origins whose pages may call the API")
      ->type_name("ORIGIN[,ORIGIN...]")
      ->check(accepting([](const std::string& t) { return bool(parse_origins(t)); },
                        "origins (scheme://host[:port], no path) separated by commas"));
  add_setting_flags(app, args.settings);
  app.add_flag("--accept-wal", args.accept_wal,
               "replay a WAL that the opening takes for another file's, after a crash when it is "
               "this file's own: the models it damages are served as damaged, none of its writes "
               "lost (docs/storage.md, Opening)");
  app.add_flag("--charts-on-heap", args.charts_on_heap,
               "keep the loaded charts in the daemon's own memory rather than in a file beside "
               "the index that the kernel pages in as ranking reads them (docs/storage.md, What "
               "a resident model costs)");
  app.add_flag("--no-charts-companion", args.no_companion,
               "neither read nor write the charts companion beside the index, which lets a start "
               "skip reading every chart row (docs/storage.md, The charts companion)");
  if (auto exit_code = app.parse_line(argc, argv)) return exit_code;
  args.listen = *parse_listen(listen);
  args.max_body = *parse_bytes(max_body);
  args.min_body_rate = *parse_bytes(min_body_rate);
  if (!origins.empty()) args.cors_origins = *parse_origins(origins);
  return std::nullopt;
}

}  // namespace reebdex
