// Connections between requests, held by one thread (epoll) instead of a worker each: a new
// connection until its first head has ended, a kept-alive one until its next, and a closing one
// while its answer is sent and what its client still sends is dropped. cpp-httplib gives every
// connection a worker from accept to close, so clients that connect and never send, send a
// head a byte at a time or keep idle connections held the workers; here they hold a socket and a
// buffer of at most one head, and a worker is taken only once a whole head has arrived.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "api/request_head.h"
#include "core/base/result.h"

namespace reebdex {

class WaitingConnections {
 public:
  struct Timing {
    int first_byte_ms = 2'000;  // a connection sending nothing by then is closed, unanswered
    int head_ms = 10'000;       // from a head's first byte to its end (else 408)
    std::size_t max_head_bytes = 32 << 10;  // (else 431)
    // Connections held at once; past it, the one waiting longest for its head is closed, so
    // that sockets opened and never used cannot use up the daemon's file descriptors.
    std::size_t max_connections = 4096;
    // Bytes of heads held at once, all connections together: the cap above follows the file
    // descriptor limit, which may be a million, and each connection may hold a whole head. Past
    // it, the connection with bytes that has waited longest is closed.
    std::size_t max_buffered_bytes = std::size_t(64) << 20;
  };

  // A head that has ended (bytes: the head and what came after it; head_end: its length), or one
  // that cannot end within the Timing (`refusal`: headers_too_large or request_timeout).
  struct Arrival {
    int fd = -1;
    std::string bytes;
    std::size_t head_end = 0;
    std::size_t requests_left = 0;  // on this connection, this one included
    std::optional<Error> refusal;
  };
  // Called on the waiting thread, so it must not block; the connection is then the callee's.
  using OnArrival = std::function<void(Arrival)>;

  WaitingConnections(Timing timing, OnArrival on_arrival);
  ~WaitingConnections();
  WaitingConnections(const WaitingConnections&) = delete;
  WaitingConnections& operator=(const WaitingConnections&) = delete;

  // From any thread: hold `fd` until its next head has ended (`received` may hold part of it, or
  // all of it); closed at once when requests_left is 0 or the thread has stopped.
  void wait_for_head(int fd, std::string received, std::size_t requests_left);
  // From any thread: send `answer` (may be empty), stop sending, and read and drop what the
  // client still sends, 8 MiB or 500 ms at most, before closing: closing with unread bytes would
  // reset the connection, and the client might lose the answer.
  void answer_and_close(int fd, std::string answer);
  // Closes every connection held and ends the thread; what is handed over later is closed.
  void stop();

 private:
  enum class State { head, answering, lingering };
  using Clock = std::chrono::steady_clock;
  struct Held {
    State state = State::head;
    std::string bytes;  // received (state head), or still to send (answering)
    std::size_t sent = 0, dropped = 0, requests_left = 0;
    HeadScan scan;
    Clock::time_point since;     // when it began waiting
    Clock::time_point deadline;  // of the state's next step
    bool head_begun = false;
  };
  struct Handover {
    int fd;
    std::string bytes;
    std::size_t requests_left;
    bool closing;
  };

  void run();
  void take_handovers();
  void adopt(Handover handover);
  void on_ready(int fd, unsigned events);
  void read_head(int fd, Held& held);
  // Hands the connection, its head received or refused, to on_arrival_: it is no longer held.
  void hand_on(int fd, Held& held, std::size_t head_end, std::optional<Error> refusal);
  void send_answer(int fd, Held& held);
  void drop_input(int fd, Held& held);
  void expire(Clock::time_point now);
  // Closes the connection waiting longest for its head (with some of it received, when
  // `with_bytes`), else the closing one waiting longest; the descriptor closed, or -1.
  int make_room(bool with_bytes);
  // Takes `fd` out of epoll and the held connections (and their bytes out of buffered_).
  void forget(int fd);
  void close_held(int fd);
  void watch(int fd, unsigned events, bool added);

  const Timing timing_;
  const OnArrival on_arrival_;
  int epoll_ = -1, wake_ = -1;
  std::map<int, Held> held_;  // touched by the waiting thread only
  std::size_t buffered_ = 0;  // the bytes of held_, for max_buffered_bytes
  std::mutex mutex_;          // guards the two below
  std::vector<Handover> handovers_;
  bool stopped_ = false;
  std::thread thread_;
};

}  // namespace reebdex
