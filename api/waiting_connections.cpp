#include "api/waiting_connections.h"

#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>

namespace reebdex {
namespace {

constexpr int kLingerMs = 500;
// As much as a refused body is drained (BodyLimits::drain_bytes), but only for kLingerMs.
constexpr std::size_t kMaxDropped = std::size_t(8) << 20;
constexpr int kTickMs = 50;  // deadlines are checked this often at least

void close_socket(int fd) {
  ::shutdown(fd, SHUT_RDWR);
  ::close(fd);
}

}  // namespace

WaitingConnections::WaitingConnections(Timing timing, OnArrival on_arrival)
    : timing_(timing), on_arrival_(std::move(on_arrival)) {
  epoll_ = ::epoll_create1(EPOLL_CLOEXEC);
  wake_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  epoll_event event{};
  event.events = EPOLLIN;
  event.data.fd = wake_;
  ::epoll_ctl(epoll_, EPOLL_CTL_ADD, wake_, &event);
  thread_ = std::thread([this] { run(); });
}

WaitingConnections::~WaitingConnections() {
  stop();
  ::close(wake_);
  ::close(epoll_);
}

void WaitingConnections::wait_for_head(int fd, std::string received, std::size_t requests_left) {
  {
    std::lock_guard lock(mutex_);
    if (!stopped_ && requests_left > 0) {
      handovers_.push_back({fd, std::move(received), requests_left, false});
      const std::uint64_t one = 1;
      (void)!::write(wake_, &one, sizeof one);
      return;
    }
  }
  close_socket(fd);
}

void WaitingConnections::answer_and_close(int fd, std::string answer) {
  {
    std::lock_guard lock(mutex_);
    if (!stopped_) {
      handovers_.push_back({fd, std::move(answer), 0, true});
      const std::uint64_t one = 1;
      (void)!::write(wake_, &one, sizeof one);
      return;
    }
  }
  (void)!::send(fd, answer.data(), answer.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  close_socket(fd);
}

void WaitingConnections::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopped_) return;
    stopped_ = true;
    const std::uint64_t one = 1;
    (void)!::write(wake_, &one, sizeof one);
  }
  if (thread_.joinable()) thread_.join();
}

void WaitingConnections::run() {
  std::vector<epoll_event> events(256);
  Clock::time_point expired = Clock::now();
  while (true) {
    const int n = ::epoll_wait(epoll_, events.data(), int(events.size()), kTickMs);
    for (int i = 0; i < n; ++i) {
      if (events[std::size_t(i)].data.fd == wake_) {
        std::uint64_t count;
        (void)!::read(wake_, &count, sizeof count);
        continue;
      }
      on_ready(events[std::size_t(i)].data.fd, events[std::size_t(i)].events);
    }
    take_handovers();
    {
      std::lock_guard lock(mutex_);
      if (stopped_) break;
    }
    // Every tick, not after every event: the scan is over all the connections held.
    if (const auto now = Clock::now(); now - expired >= std::chrono::milliseconds(kTickMs)) {
      expire(now);
      expired = now;
    }
  }
  take_handovers();  // closed: stopped_ is set, so none comes after these
  while (!held_.empty()) close_held(held_.begin()->first);
}

void WaitingConnections::take_handovers() {
  std::vector<Handover> taken;
  {
    std::lock_guard lock(mutex_);
    taken.swap(handovers_);
  }
  for (Handover& h : taken) adopt(std::move(h));
}

void WaitingConnections::adopt(Handover handover) {
  if (held_.size() >= timing_.max_connections) make_room(false);
  const auto now = Clock::now();
  const int fd = handover.fd;
  Held& held = held_[fd];
  held = Held{};
  held.since = now;
  if (handover.closing) {
    held.state = State::answering;
    held.bytes = std::move(handover.bytes);
    buffered_ += held.bytes.size();
    held.deadline = now + std::chrono::milliseconds(timing_.head_ms);
    watch(fd, EPOLLIN | EPOLLOUT, true);
    send_answer(fd, held);
    return;
  }
  held.bytes = std::move(handover.bytes);
  buffered_ += held.bytes.size();
  held.requests_left = handover.requests_left;
  held.head_begun = !held.bytes.empty();
  held.deadline =
      now + std::chrono::milliseconds(held.head_begun ? timing_.head_ms : timing_.first_byte_ms);
  watch(fd, EPOLLIN, true);
  // A pipelined request may have come whole with the last one.
  if (held.head_begun) read_head(fd, held);
}

void WaitingConnections::on_ready(int fd, unsigned events) {
  const auto it = held_.find(fd);
  if (it == held_.end()) return;
  Held& held = it->second;
  if (held.state == State::head) {
    if (events & (EPOLLIN | EPOLLHUP | EPOLLERR)) read_head(fd, held);
    return;
  }
  if (events & (EPOLLHUP | EPOLLERR)) {
    close_held(fd);
    return;
  }
  if (events & EPOLLIN) {
    drop_input(fd, held);
    if (!held_.count(fd)) return;
  }
  if ((events & EPOLLOUT) && held.state == State::answering) send_answer(fd, held);
}

void WaitingConnections::read_head(int fd, Held& held) {
  char chunk[16 << 10];
  while (true) {
    const std::size_t end = request_head_end(held.bytes, &held.scan);
    if (end != std::string::npos) {
      hand_on(fd, held, end, std::nullopt);
      return;
    }
    if (held.bytes.size() > timing_.max_head_bytes) {
      hand_on(
          fd, held, 0,
          make_error("headers_too_large", "the request head is larger than " +
                                              std::to_string(timing_.max_head_bytes) + " bytes"));
      return;
    }
    const ssize_t n = ::recv(fd, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      close_held(fd);
      return;
    }
    if (!held.head_begun) {
      held.head_begun = true;
      held.deadline = Clock::now() + std::chrono::milliseconds(timing_.head_ms);
    }
    held.bytes.append(chunk, std::size_t(n));
    buffered_ += std::size_t(n);
    while (buffered_ > timing_.max_buffered_bytes) {
      const int closed = make_room(true);
      if (closed == fd || closed < 0) return;
    }
  }
}

void WaitingConnections::hand_on(int fd, Held& held, std::size_t head_end,
                                 std::optional<Error> refusal) {
  Arrival arrival{fd, {}, head_end, held.requests_left, std::move(refusal)};
  if (!arrival.refusal) arrival.bytes.swap(held.bytes);
  forget(fd);
  on_arrival_(std::move(arrival));
}

void WaitingConnections::send_answer(int fd, Held& held) {
  while (held.sent < held.bytes.size()) {
    const ssize_t n = ::send(fd, held.bytes.data() + held.sent, held.bytes.size() - held.sent,
                             MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    if (n <= 0) {
      close_held(fd);
      return;
    }
    held.sent += std::size_t(n);
  }
  buffered_ -= held.bytes.size();
  held.bytes.clear();
  ::shutdown(fd, SHUT_WR);
  held.state = State::lingering;
  held.deadline = Clock::now() + std::chrono::milliseconds(kLingerMs);
  watch(fd, EPOLLIN, false);
}

void WaitingConnections::drop_input(int fd, Held& held) {
  char chunk[64 << 10];
  while (true) {
    const ssize_t n = ::recv(fd, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    // A client that has stopped sending (shutdown(SHUT_WR)) may still read the answer.
    if (n == 0 && held.state == State::answering) {
      watch(fd, EPOLLOUT, false);
      return;
    }
    held.dropped += n > 0 ? std::size_t(n) : 0;
    // The client has closed, or sent more than is worth reading: done.
    if (n <= 0 || (held.state == State::lingering && held.dropped > kMaxDropped)) {
      close_held(fd);
      return;
    }
  }
}

void WaitingConnections::expire(Clock::time_point now) {
  std::vector<int> due;
  for (const auto& [fd, held] : held_)
    if (held.deadline <= now) due.push_back(fd);
  for (const int fd : due) {
    Held& held = held_[fd];
    if (held.state != State::head || !held.head_begun) {
      close_held(fd);  // an idle connection, or a closing one whose time is up
      continue;
    }
    hand_on(fd, held, 0,
            make_error("request_timeout", "the request head did not arrive within " +
                                              std::to_string(timing_.head_ms / 1000) + " s"));
  }
}

int WaitingConnections::make_room(bool with_bytes) {
  // The longest waiting: a connection still waiting for its head first, else a closing one.
  auto oldest = held_.end();
  for (auto it = held_.begin(); it != held_.end(); ++it) {
    if (with_bytes && (it->second.state != State::head || it->second.bytes.empty())) continue;
    if (oldest == held_.end()) {
      oldest = it;
      continue;
    }
    const bool head = it->second.state == State::head;
    const bool oldest_head = oldest->second.state == State::head;
    if ((head && !oldest_head) || (head == oldest_head && it->second.since < oldest->second.since))
      oldest = it;
  }
  if (oldest == held_.end()) return -1;
  const int fd = oldest->first;
  close_held(fd);
  return fd;
}

void WaitingConnections::forget(int fd) {
  const auto it = held_.find(fd);
  if (it == held_.end()) return;
  buffered_ -= it->second.bytes.size();
  ::epoll_ctl(epoll_, EPOLL_CTL_DEL, fd, nullptr);
  held_.erase(it);
}

void WaitingConnections::close_held(int fd) {
  forget(fd);
  close_socket(fd);
}

void WaitingConnections::watch(int fd, unsigned events, bool added) {
  epoll_event event{};
  event.events = events;
  event.data.fd = fd;
  if (::epoll_ctl(epoll_, added ? EPOLL_CTL_ADD : EPOLL_CTL_MOD, fd, &event) != 0 && added)
    ::epoll_ctl(epoll_, EPOLL_CTL_MOD, fd, &event);
}

}  // namespace reebdex
