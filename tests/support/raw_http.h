// One HTTP exchange over a plain loopback socket, for requests that cpp-httplib's client will not
// send (a lying Content-Length, a hand-made gzip or chunked body, half-sent or held-open requests).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <string>

namespace reebdex::testing {

struct RawResponse {
  int status = 0;  // 0 when no status line came back
  std::string head, body;
};

// A socket connected to 127.0.0.1:port, or -1.
inline int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(std::uint16_t(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// Reads one response (headers, then a Content-Length body or, without one, everything until the
// connection closes), waiting at most `timeout`.
inline RawResponse read_response(int fd, std::chrono::milliseconds timeout) {
  RawResponse r;
  std::string data;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    const std::size_t end = data.find("\r\n\r\n");
    if (end != std::string::npos) {
      r.head = data.substr(0, end);
      r.status = std::stoi(r.head.substr(9, 3));
      const std::size_t at = r.head.find("Content-Length: ");
      if (at != std::string::npos) {
        const std::size_t length = std::stoul(r.head.substr(at + 16));
        if (data.size() >= end + 4 + length) {
          r.body = data.substr(end + 4, length);
          return r;
        }
      }
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    char buffer[4096];
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    data.append(buffer, std::size_t(n));
  }
  const std::size_t end = data.find("\r\n\r\n");
  if (end != std::string::npos) r.body = data.substr(end + 4);
  return r;
}

// Reads one interim head such as "100 Continue" (a status line and headers, no body), a byte at a
// time so that nothing after it is consumed.
inline RawResponse read_head(int fd, std::chrono::milliseconds timeout) {
  RawResponse r;
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until && r.head.find("\r\n\r\n") == std::string::npos) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    char c;
    if (::recv(fd, &c, 1, 0) != 1) break;
    r.head += c;
  }
  if (r.head.size() >= 12 && r.head.rfind("HTTP/1.", 0) == 0)
    r.status = std::stoi(r.head.substr(9, 3));
  return r;
}

// Sends `request` as it is (the server may answer before all of it is sent) and reads the answer.
inline RawResponse raw_exchange(int port, const std::string& request,
                                std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const int fd = connect_to(port);
  if (fd < 0) return {};
  ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
  RawResponse r = read_response(fd, timeout);
  ::close(fd);
  return r;
}

}  // namespace reebdex::testing
