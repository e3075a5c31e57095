// One request's connection as cpp-httplib reads and writes it (httplib::Stream), from the bytes
// received with its head on: the head is replaced by its judged form (api/request_head.h)
// before cpp-httplib reads it, and bytes after the request (the next, pipelined) are kept for
// it. Bodies both ways must move at a minimum pace, so that a client trickling a body or never
// reading an answer cannot hold a worker for long.
#pragma once

#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "api/request_head.h"

namespace reebdex {

struct TransferPace {
  int read_timeout_ms = 10'000;   // the longest wait for a request's next bytes
  int write_timeout_ms = 10'000;  // the longest wait for the client to take an answer's bytes
  // Bytes a second that a body (the request's, read; the answer, written) must average once the
  // timeout above has passed: by `t` seconds after the request's head, (t - timeout) x this
  // many bytes must have moved. 0: no minimum.
  std::size_t min_bytes_per_second = 10 << 10;
};

// The numeric address ("127.0.0.1", "::1") and port of the socket's peer, or "" and 0.
std::string peer_address(int sock, int* port);

class ConnectionStream final : public httplib::Stream {
 public:
  // `received`: the request's head (its first head_end bytes) and whatever came after it.
  ConnectionStream(int sock, const TransferPace& pace, std::string received, std::size_t head_end,
                   const std::string& forwarded_head);

  bool is_readable() const override;
  bool is_writable() const override;
  ssize_t read(char* ptr, size_t size) override;
  ssize_t write(const char* ptr, size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  socket_t socket() const override { return sock_; }

  // Whether cpp-httplib read exactly the head and the Content-Length body it was handed, so
  // that what follows on the connection is the next request. A request refused before its body
  // was read (or halfway through it) leaves the body unread: were the connection kept, that
  // body would be served as a request of its own, past every check made on the first. Chunked
  // bodies are not followed to their end here, so their connections always close.
  bool read_exactly(const RequestHead& head) const;
  // Whether a read or a write was given up because the body or the answer stopped for the
  // timeout or moved slower than TransferPace::min_bytes_per_second.
  bool too_slow() const { return too_slow_; }
  const TransferPace& pace() const { return pace_; }
  // What was received past the bytes cpp-httplib read (the start of the next request).
  std::string unread() const { return buffer_.substr(at_); }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr std::size_t kChunk = 16 << 10;

  // Milliseconds to wait for the socket: the timeout, or less when the pace's deadline for
  // `moved` bytes since `since` comes first.
  int wait_ms(int timeout_ms, Clock::time_point since, std::uint64_t moved) const;
  ssize_t receive(char* ptr, std::size_t size);
  ssize_t fill();

  int sock_;
  TransferPace pace_;
  std::string buffer_;
  std::size_t at_ = 0;
  std::uint64_t delivered_ = 0;  // bytes handed to cpp-httplib, the judged head's included
  std::uint64_t written_ = 0;
  Clock::time_point started_;    // when the head was judged
  Clock::time_point answering_;  // the first write of the answer
  mutable bool too_slow_ = false;
};

}  // namespace reebdex
