#include "api/connection_stream.h"

#include <linux/sockios.h>
#include <netdb.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace reebdex {
namespace {

using Clock = std::chrono::steady_clock;

// poll() for one event, retried on EINTR: > 0 ready, 0 timed out, < 0 error.
int wait_for(int sock, short events, int timeout_ms) {
  pollfd p{sock, events, 0};
  const auto deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (true) {
    const int n = ::poll(&p, 1, timeout_ms);
    if (n >= 0 || errno != EINTR) return n > 0 && (p.revents & POLLNVAL) ? -1 : n;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    timeout_ms = left <= 0 ? 0 : int(left);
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

}  // namespace

std::string peer_address(int sock, int* port) {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  *port = 0;
  if (::getpeername(sock, reinterpret_cast<sockaddr*>(&address), &length) != 0) return {};
  return numeric_host(address, length, port);
}

ConnectionStream::ConnectionStream(int sock, const TransferPace& pace, std::string received,
                                   std::size_t head_end, const std::string& forwarded_head)
    : sock_(sock),
      pace_(pace),
      buffer_(forwarded_head + received.substr(head_end)),
      started_(Clock::now()) {}

int ConnectionStream::wait_ms(int timeout_ms, Clock::time_point since, std::uint64_t moved) const {
  if (pace_.min_bytes_per_second == 0) return timeout_ms;
  // The pace's deadline: the timeout's grace, then a second for each min_bytes_per_second.
  const auto deadline = since + std::chrono::milliseconds(timeout_ms) +
                        std::chrono::milliseconds(moved * 1000 / pace_.min_bytes_per_second);
  const long long left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  if (left >= timeout_ms) return timeout_ms;
  return left <= 0 ? 0 : int(left);
}

bool ConnectionStream::is_readable() const {
  if (at_ < buffer_.size()) return true;
  const int ms = wait_ms(pace_.read_timeout_ms, started_, delivered_);
  const int ready = wait_for(sock_, POLLIN, ms);
  if (ready == 0) too_slow_ = true;  // stopped for the timeout, or behind the pace
  return ready > 0;
}

bool ConnectionStream::is_writable() const {
  // What the client has taken: bytes written less those still queued in the kernel unacknowledged
  // (which may be megabytes, all accepted by the first write).
  int queued = 0;
  if (::ioctl(sock_, SIOCOUTQ, &queued) != 0 || queued < 0) queued = 0;
  const std::uint64_t taken = written_ - std::min<std::uint64_t>(written_, std::uint64_t(queued));
  const int ms = wait_ms(pace_.write_timeout_ms, written_ ? answering_ : Clock::now(), taken);
  const int ready = wait_for(sock_, POLLOUT, ms);
  if (ready == 0) too_slow_ = true;
  return ready > 0;
}

ssize_t ConnectionStream::read(char* ptr, size_t size) {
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

ssize_t ConnectionStream::write(const char* ptr, size_t size) {
  if (written_ == 0) answering_ = Clock::now();
  if (!is_writable()) return -1;
  ssize_t n;
  do n = ::send(sock_, ptr, size, MSG_NOSIGNAL);
  while (n < 0 && errno == EINTR);
  if (n > 0) written_ += std::uint64_t(n);
  return n;
}

void ConnectionStream::get_remote_ip_and_port(std::string& ip, int& port) const {
  ip = peer_address(sock_, &port);
}

void ConnectionStream::get_local_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage address{};
  socklen_t length = sizeof address;
  if (::getsockname(sock_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
    ip = numeric_host(address, length, &port);
}

bool ConnectionStream::read_exactly(const RequestHead& head) const {
  return !head.chunked && delivered_ == head.forwarded.size() + head.content_length;
}

ssize_t ConnectionStream::receive(char* ptr, std::size_t size) {
  ssize_t n;
  do n = ::recv(sock_, ptr, size, 0);
  while (n < 0 && errno == EINTR);
  return n;
}

// Appends what the socket has (up to 64 KiB); the byte count, 0 at end of stream, < 0 error.
ssize_t ConnectionStream::fill() {
  char chunk[64 << 10];
  const ssize_t n = receive(chunk, sizeof chunk);
  if (n > 0) buffer_.append(chunk, std::size_t(n));
  return n;
}

}  // namespace reebdex
