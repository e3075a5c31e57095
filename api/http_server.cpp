#include "api/http_server.h"

#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <ctime>
#include <string_view>
#include <utility>

#include "api/error_status.h"
#include "api/json_text.h"
#include "api/signature_json.h"

namespace reebdex {
namespace {

const char* reason_phrase(int status) {
  switch (status) {
    case 400:
      return "Bad Request";
    case 404:
      return "Not Found";
    case 405:
      return "Method Not Allowed";
    case 408:
      return "Request Timeout";
    case 414:
      return "URI Too Long";
    case 431:
      return "Request Header Fields Too Large";
    case 501:
      return "Not Implemented";
    case 503:
      return "Service Unavailable";
    case 505:
      return "HTTP Version Not Supported";
    default:
      return "Error";
  }
}

std::string path_of(const std::string& target) {
  return target.substr(0, target.find('?'));
}

thread_local const ConnectionStream* t_serving = nullptr;

// Milliseconds for poll(), clamped: a timeout of years is as good as none, and must not wrap.
int timeout_ms(time_t sec, time_t usec) {
  constexpr time_t kMaxSeconds = 1 << 20;
  return int(std::min(sec, kMaxSeconds) * 1000 + usec / 1000);
}

// Connections waiting between requests: what the file descriptors allow, less room for the
// workers' connections and the daemon's own files.
std::size_t waiting_capacity(const ServingLimits& limits) {
  if (limits.max_waiting) return limits.max_waiting;
  rlimit files{};
  if (::getrlimit(RLIMIT_NOFILE, &files) != 0 || files.rlim_cur == RLIM_INFINITY) return 4096;
  const std::size_t reserved =
      limits.workers + HttpServer::queue_limit(limits) + limits.health_workers + 256;
  return files.rlim_cur > reserved + 64 ? std::size_t(files.rlim_cur) - reserved : 64;
}

}  // namespace

// The task queue cpp-httplib's accept loop hands each connection to: it runs the hand-over
// (process_and_close_socket) on the accepting thread itself, and owns what serves connections
// from then on, for as long as the server listens.
class HttpServer::Connections final : public httplib::TaskQueue {
 public:
  explicit Connections(HttpServer& server)
      : server_(server),
        pace_{timeout_ms(server.read_timeout_sec_, server.read_timeout_usec_),
              timeout_ms(server.write_timeout_sec_, server.write_timeout_usec_),
              server.serving.min_bytes_per_second},
        workers_(server.serving.workers, unauthenticated_share(server.serving),
                 queue_limit(server.serving), server.serving.health_workers),
        waiting_(WaitingConnections::Timing{timeout_ms(server.keep_alive_timeout_sec_, 0),
                                            pace_.read_timeout_ms, server.head_limits.max_bytes,
                                            waiting_capacity(server.serving)},
                 [&server](WaitingConnections::Arrival a) { server.arrived(std::move(a)); }) {
    server_.connections_ = this;
    // cpp-httplib 0.11 listens with a backlog of 5: a burst of connections overflows it, and a
    // client whose handshake is dropped retries a second later. Linux takes a new backlog from
    // a second listen().
    ::listen(server.svr_sock_, SOMAXCONN);
  }
  ~Connections() override { shutdown(); }

  void enqueue(std::function<void()> fn) override { fn(); }
  // The requests whose heads have arrived are served; connections still waiting are closed.
  void shutdown() override {
    waiting_.stop();
    workers_.stop();
    server_.connections_ = nullptr;
  }

  static std::size_t unauthenticated_share(const ServingLimits& limits) {
    return limits.unauthenticated_workers ? limits.unauthenticated_workers
                                          : std::max<std::size_t>(2, limits.workers / 8);
  }

  HttpServer& server_;
  const TransferPace pace_;
  RequestWorkers workers_;
  WaitingConnections waiting_;  // last: stopped and destroyed first, so it hands nothing on late
};

std::size_t HttpServer::queue_limit(const ServingLimits& limits) {
  return limits.max_queued ? limits.max_queued : std::max<std::size_t>(1, limits.workers);
}

HttpServer::HttpServer() {
  new_task_queue = [this] { return new Connections(*this); };
}

bool HttpServer::process_and_close_socket(socket_t sock) {
  connections_->waiting_.wait_for_head(sock, {}, keep_alive_max_count_);
  return true;
}

void HttpServer::arrived(WaitingConnections::Arrival arrival) {
  Connections& connections = *connections_;
  HeadCheck check;
  check.refusal = arrival.refusal;
  if (!check.refusal)
    check = check_request_head(std::string_view(arrival.bytes).substr(0, arrival.head_end),
                               head_limits);
  if (check.refusal) {
    connections.waiting_.answer_and_close(arrival.fd, refusal_answer(arrival.fd, check));
    return;
  }
  const RequestClass kind = classify ? classify(check.head) : RequestClass::keyed;
  // What a refusal's answer and log line read of the head: its method and target, not a copy of
  // every field (the head itself goes on to the worker).
  HeadCheck busy;
  busy.head.method = check.head.method;
  busy.head.target = check.head.target;
  // Refused for its key: answered here, so that a keyless client asking in turn never finds its
  // share still held by its previous refusal's worker, nor holds one.
  if (kind == RequestClass::unauthenticated && refuse_without_key) {
    if (auto refused = refuse_without_key(check.head)) {
      busy.refusal = std::move(refused);
      connections.waiting_.answer_and_close(arrival.fd, refusal_answer(arrival.fd, busy));
      return;
    }
  }
  auto job = [this, fd = arrival.fd, received = std::move(arrival.bytes), end = arrival.head_end,
              head = std::move(check.head), left = arrival.requests_left]() mutable {
    serve(fd, std::move(received), end, head, left);
  };
  if (connections.workers_.submit(kind, std::move(job))) return;
  if (kind == RequestClass::keyed)
    busy.refusal = make_error("workers_busy", "the " + std::to_string(serving.workers) +
                                                  " workers are busy and " +
                                                  std::to_string(queue_limit(serving)) +
                                                  " requests wait for them: try again later");
  else
    busy.refusal = make_error("unauthenticated_busy",
                              "the workers for requests without a key are all busy (" +
                                  std::to_string(Connections::unauthenticated_share(serving)) +
                                  "): send a key, or try again later");
  connections.waiting_.answer_and_close(arrival.fd, refusal_answer(arrival.fd, busy));
}

void HttpServer::serve(int fd, std::string received, std::size_t head_end, const RequestHead& head,
                       std::size_t requests_left) {
  Connections& connections = *connections_;
  ConnectionStream stream(fd, connections.pace_, std::move(received), head_end, head.forwarded);
  bool closed = false;
  t_serving = &stream;
  const bool served = process_request(stream, requests_left <= 1 || head.chunked, closed, nullptr);
  t_serving = nullptr;
  if (served && !closed && requests_left > 1 && stream.read_exactly(head))
    connections.waiting_.wait_for_head(fd, stream.unread(), requests_left - 1);
  else
    connections.waiting_.answer_and_close(fd, {});
}

std::string HttpServer::refusal_answer(int fd, const HeadCheck& check) {
  Error error = *check.refusal;
  std::string allow;
  if (error.code == "method_not_allowed") {
    const std::string path = path_of(check.head.target);
    allow = allowed_methods ? allowed_methods(path) : std::string();
    if (allow.empty())
      error = make_error("not_found", "no route for " + check.head.method + " " + path);
    else
      error.message += "; " + path + " allows " + allow;
  }
  const int status = http_status_for(error);
  const std::string body = json_text(error_to_json(error));
  std::string answer =
      "HTTP/1.1 " + std::to_string(status) + " " + reason_phrase(status) +
      "\r\nContent-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) +
      "\r\nConnection: close\r\n";
  if (!allow.empty()) answer += "Allow: " + allow + "\r\n";
  if (status == 503) answer += "Retry-After: 1\r\n";
  if (status == 401) answer += "WWW-Authenticate: Bearer\r\n";
  // An answer to HEAD has no body (its Content-Length says what GET's would be).
  answer += "\r\n" + (check.head.method == "HEAD" ? std::string() : body);
  if (on_refusal) {
    HeadRefusal refusal{{}, check.head.method, check.head.target, status, error};
    int port = 0;
    refusal.remote_addr = peer_address(fd, &port);
    on_refusal(refusal);
  }
  return answer;
}

bool serving_client_gone() {
  if (!t_serving) return false;
  const int sock = t_serving->socket();
  pollfd p{sock, POLLIN | POLLRDHUP, 0};
  if (::poll(&p, 1, 0) <= 0) return false;
  if (p.revents & (POLLRDHUP | POLLHUP | POLLERR | POLLNVAL)) return true;
  char byte;
  const ssize_t n = ::recv(sock, &byte, 1, MSG_PEEK | MSG_DONTWAIT);
  return n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR);
}

std::optional<Error> serving_body_too_slow() {
  if (!t_serving || !t_serving->too_slow()) return std::nullopt;
  const TransferPace& pace = t_serving->pace();
  return make_error("request_timeout",
                    "the body stopped for " + std::to_string(pace.read_timeout_ms / 1000) +
                        " s, or came slower than " + std::to_string(pace.min_bytes_per_second) +
                        " bytes a second after its first " +
                        std::to_string(pace.read_timeout_ms / 1000) +
                        " s (--read-timeout, --min-body-rate)");
}

}  // namespace reebdex
