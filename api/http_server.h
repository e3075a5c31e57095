// cpp-httplib's server with the daemon's own connection loop: each request's head is read and
// judged here (api/request_head.h) before cpp-httplib parses it, so its bounds and framing rules
// hold for every route and before any key is checked. The rest (routing, bodies, answers) is
// cpp-httplib's, through its Server::process_request.
#pragma once

#include <httplib.h>

#include <functional>
#include <string>

#include "api/request_head.h"

namespace reebdex {

// A request refused at its head, for the log and the metrics.
struct HeadRefusal {
  std::string remote_addr;
  std::string method, target;  // empty when the request line itself was refused
  int status = 0;
  Error error;
};

class HttpServer : public httplib::Server {
 public:
  HeadLimits head_limits;
  // The methods a path is served with ("GET, DELETE"), for the Allow of a 405; empty when no
  // route has the path (the refusal is then 404).
  std::function<std::string(const std::string& path)> allowed_methods;
  std::function<void(const HeadRefusal&)> on_refusal;

 private:
  bool process_and_close_socket(socket_t sock) override;
  // Answers a refused head with its JSON error and Connection: close.
  void refuse(httplib::Stream& stream, const HeadCheck& check);
};

// Whether the client of the request this thread is serving has closed its connection (or reset
// it): its answer can no longer be delivered. False on a thread that serves no request.
bool serving_client_gone();

}  // namespace reebdex
