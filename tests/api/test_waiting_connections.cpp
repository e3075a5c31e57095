// The connections' thread (api/waiting_connections.h) over real loopback sockets: a head is
// handed on whole (also when it came a byte at a time, or with its body), a head too large or too
// slow is handed on as a refusal, a connection that never sends is closed, a refusal is sent
// and the connection closed, and past the cap the connection waiting longest is closed.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "api/waiting_connections.h"
#include "support/raw_http.h"

namespace {

using namespace reebdex;
using reebdex::testing::read_response;
using std::chrono::milliseconds;

// A listening loopback socket; connect() gives the client end, accept_one() the server's.
struct Listener {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  Listener() {
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
    ::listen(fd, 64);
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  }
  ~Listener() { ::close(fd); }
  int connect() {
    const int c = ::socket(AF_INET, SOCK_STREAM, 0);
    ::connect(c, reinterpret_cast<const sockaddr*>(&address), sizeof address);
    return c;
  }
  int accept_one() { return ::accept(fd, nullptr, nullptr); }
};

// What the waiting thread handed on.
class Arrivals {
 public:
  WaitingConnections::OnArrival callback() {
    return [this](WaitingConnections::Arrival a) {
      std::lock_guard lock(mutex_);
      arrivals_.push_back(std::move(a));
      changed_.notify_all();
    };
  }
  // The first arrival, waiting up to `limit` for it.
  std::optional<WaitingConnections::Arrival> next(milliseconds limit) {
    std::unique_lock lock(mutex_);
    if (!changed_.wait_for(lock, limit, [&] { return !arrivals_.empty(); })) return std::nullopt;
    auto a = std::move(arrivals_.front());
    arrivals_.erase(arrivals_.begin());
    return a;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<WaitingConnections::Arrival> arrivals_;
};

bool closed_by_peer(int fd, milliseconds within) {
  pollfd p{fd, POLLIN, 0};
  if (::poll(&p, 1, int(within.count())) <= 0) return false;
  char byte;
  return ::recv(fd, &byte, 1, MSG_DONTWAIT) == 0;
}

WaitingConnections::Timing timing() {
  WaitingConnections::Timing t;
  t.first_byte_ms = 300;
  t.head_ms = 500;
  t.max_head_bytes = 1024;
  t.max_connections = 100;
  return t;
}

TEST(WaitingConnections, AHeadSentByteByByteIsHandedOnWholeWithWhatFollows) {
  Listener listener;
  Arrivals arrivals;
  WaitingConnections waiting(timing(), arrivals.callback());
  const int client = listener.connect();
  waiting.wait_for_head(listener.accept_one(), {}, 3);
  const std::string request = "GET /health HTTP/1.1\r\nHost: x\r\n\r\nGET /next";
  for (const char c : request) {
    ::send(client, &c, 1, MSG_NOSIGNAL);
    std::this_thread::sleep_for(milliseconds(2));
  }
  auto a = arrivals.next(milliseconds(2000));
  ASSERT_TRUE(a);
  EXPECT_FALSE(a->refusal);
  EXPECT_EQ(a->head_end, request.find("GET /next"));
  EXPECT_EQ(a->requests_left, 3u);
  std::this_thread::sleep_for(milliseconds(50));
  ::close(a->fd);
  ::close(client);
}

TEST(WaitingConnections, AHeadTooLargeOrTooSlowIsARefusal) {
  Listener listener;
  Arrivals arrivals;
  WaitingConnections waiting(timing(), arrivals.callback());
  const int large = listener.connect();
  waiting.wait_for_head(listener.accept_one(), {}, 1);
  const std::string big = "GET / HTTP/1.1\r\nX: " + std::string(2000, 'a');
  ::send(large, big.data(), big.size(), MSG_NOSIGNAL);
  auto a = arrivals.next(milliseconds(2000));
  ASSERT_TRUE(a && a->refusal);
  EXPECT_EQ(a->refusal->code, "headers_too_large");
  ::close(a->fd);

  const int slow = listener.connect();
  waiting.wait_for_head(listener.accept_one(), {}, 1);
  ::send(slow, "GET / HT", 8, MSG_NOSIGNAL);
  a = arrivals.next(milliseconds(2000));
  ASSERT_TRUE(a && a->refusal);
  EXPECT_EQ(a->refusal->code, "request_timeout");
  ::close(a->fd);
  ::close(large);
  ::close(slow);
}

TEST(WaitingConnections, AConnectionThatNeverSendsIsClosedUnanswered) {
  Listener listener;
  Arrivals arrivals;
  WaitingConnections waiting(timing(), arrivals.callback());
  const int client = listener.connect();
  waiting.wait_for_head(listener.accept_one(), {}, 1);
  EXPECT_TRUE(closed_by_peer(client, milliseconds(2000)));
  EXPECT_FALSE(arrivals.next(milliseconds(10)));
  ::close(client);
}

TEST(WaitingConnections, ARefusalIsSentThenTheConnectionCloses) {
  Listener listener;
  Arrivals arrivals;
  WaitingConnections waiting(timing(), arrivals.callback());
  const int client = listener.connect();
  // The client is still sending a body: it is dropped, not left to reset the connection.
  const std::string body(200'000, 'b');
  ::send(client, body.data(), body.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  waiting.answer_and_close(listener.accept_one(),
                           "HTTP/1.1 401 Unauthorized\r\nContent-Length: 2\r\n\r\nno");
  const auto r = read_response(client, milliseconds(2000));
  EXPECT_EQ(r.status, 401);
  EXPECT_EQ(r.body, "no");
  EXPECT_TRUE(closed_by_peer(client, milliseconds(2000)));
  ::close(client);
}

TEST(WaitingConnections, PastTheCapTheLongestWaitingIsClosed) {
  Listener listener;
  Arrivals arrivals;
  WaitingConnections::Timing t = timing();
  t.first_byte_ms = 10'000;
  t.max_connections = 4;
  WaitingConnections waiting(t, arrivals.callback());
  std::vector<int> clients;
  for (int i = 0; i < 6; ++i) {
    clients.push_back(listener.connect());
    waiting.wait_for_head(listener.accept_one(), {}, 1);
    std::this_thread::sleep_for(milliseconds(20));
  }
  EXPECT_TRUE(closed_by_peer(clients[0], milliseconds(1000)));
  EXPECT_TRUE(closed_by_peer(clients[1], milliseconds(1000)));
  for (int i = 2; i < 6; ++i)
    EXPECT_FALSE(closed_by_peer(clients[std::size_t(i)], milliseconds(50)));
  for (int c : clients) ::close(c);
}

// The heads held are bounded in bytes, not only in connections (whose cap follows the file
// descriptor limit, which may be a million): past the budget, the oldest partial head is closed,
// an idle connection is kept.
TEST(WaitingConnections, PastTheByteBudgetTheOldestPartialHeadIsClosed) {
  Listener listener;
  Arrivals arrivals;
  WaitingConnections::Timing t = timing();
  t.first_byte_ms = t.head_ms = 10'000;
  t.max_head_bytes = 32 << 10;
  t.max_buffered_bytes = 31'000;  // three of the partial heads below
  WaitingConnections waiting(t, arrivals.callback());
  const int idle = listener.connect();
  waiting.wait_for_head(listener.accept_one(), {}, 1);
  const std::string part = "GET / HTTP/1.1\r\nX: " + std::string(10'000, 'a');
  std::vector<int> clients;
  for (int i = 0; i < 5; ++i) {
    clients.push_back(listener.connect());
    waiting.wait_for_head(listener.accept_one(), {}, 1);
    ::send(clients.back(), part.data(), part.size(), MSG_NOSIGNAL);
    std::this_thread::sleep_for(milliseconds(50));
  }
  EXPECT_TRUE(closed_by_peer(clients[0], milliseconds(1000)));
  EXPECT_TRUE(closed_by_peer(clients[1], milliseconds(1000)));
  for (int i = 2; i < 5; ++i)
    EXPECT_FALSE(closed_by_peer(clients[std::size_t(i)], milliseconds(50))) << i;
  EXPECT_FALSE(closed_by_peer(idle, milliseconds(50)));
  EXPECT_FALSE(arrivals.next(milliseconds(10)));
  for (int c : clients) ::close(c);
  ::close(idle);
}

// A client that has sent its request and shut its side (shutdown(SHUT_WR), as `nc -N` does)
// still reads the whole answer, however long it takes to send: its end of stream is not a close.
TEST(WaitingConnections, AHalfClosedClientGetsTheWholeAnswer) {
  Listener listener;
  Arrivals arrivals;
  WaitingConnections::Timing t = timing();
  t.head_ms = 5'000;
  WaitingConnections waiting(t, arrivals.callback());
  const int client = ::socket(AF_INET, SOCK_STREAM, 0);
  const int small = 4096;  // so that the answer cannot sit whole in the socket buffers
  ::setsockopt(client, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  ::connect(client, reinterpret_cast<const sockaddr*>(&listener.address), sizeof listener.address);
  const int server = listener.accept_one();
  ::setsockopt(server, SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
  ::shutdown(client, SHUT_WR);
  const std::string body(8 << 20, 'b');
  waiting.answer_and_close(server, "HTTP/1.1 200 OK\r\nContent-Length: " +
                                       std::to_string(body.size()) + "\r\n\r\n" + body);
  std::this_thread::sleep_for(milliseconds(200));  // the waiting thread has seen the end of stream
  const auto r = read_response(client, milliseconds(4000));
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(r.body.size(), body.size());
  ::close(client);
}

}  // namespace
