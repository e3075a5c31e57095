// cpp-httplib's server with the daemon's own connection handling. cpp-httplib gives each
// connection a worker from accept to close; here a connection waits for each request's head
// without a worker (api/waiting_connections.h), the head is judged (api/request_head.h) before
// cpp-httplib parses it, so its bounds and framing rules hold for every route and before any key
// is checked, and the request then takes a worker of its class (api/request_workers.h). The rest
// (routing, bodies, answers) is cpp-httplib's, through its Server::process_request, over a
// stream that holds bodies both ways to a minimum pace (api/connection_stream.h).
#pragma once

#include <httplib.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "api/connection_stream.h"
#include "api/request_head.h"
#include "api/request_workers.h"
#include "api/waiting_connections.h"

namespace reebdex {

// A request refused at its head, for the log and the metrics.
struct HeadRefusal {
  std::string remote_addr;
  std::string method, target;  // empty when the request line itself was refused
  int status = 0;
  Error error;
};

struct ServingLimits {
  std::size_t workers = 128;  // threads serving requests
  // Of those, the most that requests without a key (on a daemon with keys) hold at once; past
  // it they are answered 503 unauthenticated_busy at once. 0: workers / 8, at least 2.
  std::size_t unauthenticated_workers = 0;
  std::size_t health_workers = 2;  // threads of their own for /health and /ready
  // Keyed requests waiting for a worker; past it they are answered 503 workers_busy at once.
  // 0: as many as the workers.
  std::size_t max_queued = 0;
  std::size_t min_bytes_per_second = 10 << 10;  // TransferPace
  // Connections waiting between requests; 0: from the file descriptor limit.
  std::size_t max_waiting = 0;
};

class HttpServer : public httplib::Server {
 public:
  HttpServer();

  HeadLimits head_limits;
  ServingLimits serving;
  // The methods a path is served with ("GET, DELETE"), for the Allow of a 405; empty when no
  // route has the path (the refusal is then 404).
  std::function<std::string(const std::string& path)> allowed_methods;
  std::function<void(const HeadRefusal&)> on_refusal;
  // Who sends a judged head, for the workers it may take; every request is keyed without it.
  std::function<RequestClass(const RequestHead&)> classify;
  // For a request without a key: the refusal its head alone decides (a route that needs a key),
  // answered by the waiting thread, so that it takes no worker and its body is never read.
  std::function<std::optional<Error>(const RequestHead&)> refuse_without_key;

  // Keyed requests that may wait for a worker: ServingLimits::max_queued, or the workers.
  static std::size_t queue_limit(const ServingLimits& limits);

 private:
  class Connections;

  // Called on the accepting thread (Connections runs it there): hands the socket over.
  bool process_and_close_socket(socket_t sock) override;
  // On the waiting thread: judges the head, then answers a refusal or hands the request on.
  void arrived(WaitingConnections::Arrival arrival);
  // On a worker: the request, then the connection waits for the next or closes.
  void serve(int fd, std::string received, std::size_t head_end, const RequestHead& head,
             std::size_t requests_left);
  // A refusal's bytes (its JSON error, Connection: close), logged and counted.
  std::string refusal_answer(int fd, const HeadCheck& check);

  Connections* connections_ = nullptr;  // while listening
};

// Whether the client of the request this thread is serving has closed its connection (or reset
// it): its answer can no longer be delivered. False on a thread that serves no request.
bool serving_client_gone();

// request_timeout when the body of the request this thread serves came slower than the minimum
// pace and its reading was given up; nullopt otherwise.
std::optional<Error> serving_body_too_slow();

}  // namespace reebdex
