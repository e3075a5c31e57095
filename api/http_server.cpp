#include "api/http_server.h"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>

#include "api/error_status.h"
#include "api/json_text.h"
#include "api/signature_json.h"

namespace reebdex {
namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : int(std::min<long long>(left, 1 << 30));
}

// poll() for one event, retried on EINTR: > 0 ready, 0 timed out, < 0 error.
int wait_for(int sock, short events, int timeout_ms) {
  pollfd p{sock, events, 0};
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (true) {
    const int n = ::poll(&p, 1, timeout_ms);
    if (n >= 0 || errno != EINTR) return n > 0 && (p.revents & POLLNVAL) ? -1 : n;
    timeout_ms = remaining_ms(deadline);
  }
}

std::string numeric_host(const sockaddr_storage& address, socklen_t length, int* port) {
  char host[NI_MAXHOST] = "", service[NI_MAXSERV] = "";
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, host, sizeof host, service,
                    sizeof service, NI_NUMERICHOST | NI_NUMERICSERV) != 0)
    return {};
  *port = std::atoi(service);
  return host;
}

// The connection's socket, read through a buffer that lives as long as the connection: bytes
// that arrive after one request (the next, pipelined) are kept for it, and a head can be
// replaced by its judged form before cpp-httplib reads it.
class ConnectionStream final : public httplib::Stream {
 public:
  ConnectionStream(int sock, int read_timeout_ms, int write_timeout_ms)
      : sock_(sock), read_timeout_ms_(read_timeout_ms), write_timeout_ms_(write_timeout_ms) {}

  bool is_readable() const override {
    return at_ < buffer_.size() || wait_for(sock_, POLLIN, read_timeout_ms_) > 0;
  }
  bool is_writable() const override { return wait_for(sock_, POLLOUT, write_timeout_ms_) > 0; }

  ssize_t read(char* ptr, size_t size) override {
    if (at_ == buffer_.size()) {
      buffer_.clear();
      at_ = 0;
      if (!is_readable()) return -1;
      // Large reads (bodies) go straight to the caller; small ones (cpp-httplib reads its line
      // reader's bytes one at a time) come from the buffer.
      if (size >= kChunk) {
        const ssize_t n = receive(ptr, size);
        if (n > 0) delivered_ += std::uint64_t(n);
        return n;
      }
      if (fill() <= 0) return -1;
    }
    const std::size_t n = std::min(size, buffer_.size() - at_);
    std::memcpy(ptr, buffer_.data() + at_, n);
    at_ += n;
    delivered_ += n;
    return ssize_t(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!is_writable()) return -1;
    ssize_t n;
    do n = ::send(sock_, ptr, size, MSG_NOSIGNAL);
    while (n < 0 && errno == EINTR);
    return n;
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getpeername(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      ip = numeric_host(address, length, &port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    if (::getsockname(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      ip = numeric_host(address, length, &port);
  }
  socket_t socket() const override { return sock_; }

  // Waits up to timeout_ms for the first byte of a request, while the server runs.
  bool wait_for_request(int timeout_ms, const std::atomic<socket_t>& server_socket) const {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    while (at_ == buffer_.size()) {
      if (server_socket == INVALID_SOCKET) return false;
      const int ready = wait_for(sock_, POLLIN, std::min(remaining_ms(deadline), 50));
      if (ready < 0) return false;
      if (ready > 0) return true;
      if (remaining_ms(deadline) == 0) return false;
    }
    return true;
  }

  // After an answer sent before the request was read: stop sending, and read what the client
  // still sends (up to 1 MiB, for 500 ms) so that closing does not reset the connection before
  // the client has read the answer.
  void linger() {
    ::shutdown(sock_, SHUT_WR);
    const auto deadline = Clock::now() + std::chrono::milliseconds(500);
    char chunk[64 << 10];
    for (std::size_t drained = 0; drained < (1u << 20);) {
      if (wait_for(sock_, POLLIN, remaining_ms(deadline)) <= 0) return;
      const ssize_t n = receive(chunk, sizeof chunk);
      if (n <= 0) return;
      drained += std::size_t(n);
    }
  }

  enum class Head { ready, closed, refused };

  // Reads the next head within timeout_ms of now and judges it. On `ready` the judged head is
  // what cpp-httplib reads next; on `refused`, `check` says why.
  Head read_head(const HeadLimits& limits, int timeout_ms, HeadCheck& check) {
    const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
    std::size_t end;
    HeadScan scan;
    while ((end = request_head_end(pending(), &scan)) == std::string_view::npos) {
      if (pending().size() > limits.max_bytes) {
        check.refusal =
            make_error("headers_too_large", "the request head is larger than " +
                                                std::to_string(limits.max_bytes) + " bytes");
        return Head::refused;
      }
      const int ready = wait_for(sock_, POLLIN, remaining_ms(deadline));
      if (ready == 0 && !pending().empty()) {
        check.refusal = make_error("request_timeout", "the request head did not arrive within " +
                                                          std::to_string(timeout_ms / 1000) + " s");
        return Head::refused;
      }
      if (ready <= 0 || fill() <= 0) return Head::closed;
    }
    check = check_request_head(pending().substr(0, end), limits);
    if (check.refusal) return Head::refused;
    buffer_ = check.head.forwarded + buffer_.substr(at_ + end);
    at_ = 0;
    delivered_ = 0;
    return Head::ready;
  }

  // Whether cpp-httplib read exactly the head and the Content-Length body it was handed, so
  // that what follows on the connection is the next request. A request refused before its body
  // was read (or halfway through it) leaves the body unread: were the connection kept, that
  // body would be served as a request of its own, past every check made on the first. Chunked
  // bodies are not followed to their end here, so their connections always close.
  bool read_exactly(const RequestHead& head) const {
    return !head.chunked && delivered_ == head.forwarded.size() + head.content_length;
  }

 private:
  static constexpr std::size_t kChunk = 16 << 10;

  std::string_view pending() const { return std::string_view(buffer_).substr(at_); }

  ssize_t receive(char* ptr, std::size_t size) {
    ssize_t n;
    do n = ::recv(sock_, ptr, size, 0);
    while (n < 0 && errno == EINTR);
    return n;
  }

  // Appends what the socket has (up to 64 KiB); the byte count, 0 at end of stream, < 0 error.
  ssize_t fill() {
    char chunk[64 << 10];
    const ssize_t n = receive(chunk, sizeof chunk);
    if (n > 0) buffer_.append(chunk, std::size_t(n));
    return n;
  }

  int sock_;
  int read_timeout_ms_, write_timeout_ms_;
  std::string buffer_;
  std::size_t at_ = 0;
  std::uint64_t delivered_ = 0;  // bytes read by cpp-httplib since the last head was judged
};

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

}  // namespace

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

bool HttpServer::process_and_close_socket(socket_t sock) {
  ConnectionStream stream(sock, timeout_ms(read_timeout_sec_, read_timeout_usec_),
                          timeout_ms(write_timeout_sec_, write_timeout_usec_));
  bool served = false;
  for (std::size_t left = keep_alive_max_count_; left > 0; --left) {
    if (!stream.wait_for_request(timeout_ms(keep_alive_timeout_sec_, 0), svr_sock_)) break;
    HeadCheck check;
    const auto head =
        stream.read_head(head_limits, timeout_ms(read_timeout_sec_, read_timeout_usec_), check);
    if (head == ConnectionStream::Head::closed) break;
    if (head == ConnectionStream::Head::refused) {
      refuse(stream, check);
      stream.linger();
      served = false;
      break;
    }
    bool closed = false;
    t_serving = &stream;
    served = process_request(stream, left == 1 || check.head.chunked, closed, nullptr);
    t_serving = nullptr;
    if (!served || closed || !stream.read_exactly(check.head)) break;
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return served;
}

void HttpServer::refuse(httplib::Stream& stream, const HeadCheck& check) {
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
  answer += "\r\n" + body;
  stream.write(answer.data(), answer.size());
  if (on_refusal) {
    HeadRefusal refusal{{}, check.head.method, check.head.target, status, error};
    int port = 0;
    stream.get_remote_ip_and_port(refusal.remote_addr, port);
    on_refusal(refusal);
  }
}

}  // namespace reebdex
