// The minimum pace of bodies both ways (api/connection_stream.h), over a real loopback TCP
// connection with small socket buffers: a request body or an answer that moves slower than the
// pace is given up soon after the timeout's grace, one that keeps it is not.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "api/connection_stream.h"

namespace {

using namespace reebdex;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// Both ends of a loopback TCP connection, with small buffers so that a writer blocks soon.
struct SocketPair {
  int server = -1, client = -1;
  SocketPair() {
    const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    ::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address);
    ::listen(listener, 1);
    ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
    client = ::socket(AF_INET, SOCK_STREAM, 0);
    const int small = 4096;
    ::setsockopt(client, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
    ::connect(client, reinterpret_cast<sockaddr*>(&address), sizeof address);
    server = ::accept(listener, nullptr, nullptr);
    ::setsockopt(server, SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
    ::close(listener);
  }
  ~SocketPair() {
    ::close(server);
    ::close(client);
  }
};

const std::string kHead = "POST / HTTP/1.1\r\nContent-Length: 1000000\r\n\r\n";

ConnectionStream stream_on(int sock, std::size_t min_rate) {
  TransferPace pace{300, 300, min_rate};
  return ConnectionStream(sock, pace, kHead, kHead.size(), kHead);
}

// Sends `chunk` bytes every `gap` from a thread, for `total` bytes or until stopped.
std::thread paced_sender(int fd, std::size_t chunk, milliseconds gap, std::size_t total,
                         std::atomic<bool>& stop) {
  return std::thread([=, &stop] {
    for (std::size_t sent = 0; sent < total && !stop; sent += chunk) {
      const std::string piece(chunk, 'x');
      if (::send(fd, piece.data(), piece.size(), MSG_NOSIGNAL) <= 0) return;
      std::this_thread::sleep_for(gap);
    }
  });
}

// Reads until `total` bytes were read or a read failed; the milliseconds it took.
double read_all(ConnectionStream& stream, std::size_t total, std::size_t* got) {
  const auto t0 = Clock::now();
  char buffer[32 << 10];
  *got = 0;
  while (*got < total + kHead.size()) {
    const ssize_t n = stream.read(buffer, sizeof buffer);
    if (n <= 0) break;
    *got += std::size_t(n);
  }
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

TEST(ConnectionStream, ABodyBehindThePaceIsGivenUp) {
  SocketPair pair;
  std::atomic<bool> stop{false};
  // 2,000 bytes a second against 10 KiB: behind once the 300 ms of grace have passed.
  std::thread sender = paced_sender(pair.client, 100, milliseconds(50), 100'000, stop);
  ConnectionStream stream = stream_on(pair.server, 10 << 10);
  std::size_t got = 0;
  const double ms = read_all(stream, 100'000, &got);
  stop = true;
  sender.join();
  EXPECT_TRUE(stream.too_slow());
  EXPECT_LT(got, 5'000u);
  EXPECT_GT(ms, 250);
  EXPECT_LT(ms, 2000);
}

TEST(ConnectionStream, ABodyThatKeepsThePaceIsReadWhole) {
  SocketPair pair;
  std::atomic<bool> stop{false};
  // 40 kB a second, for 1 s, against 10 KiB a second.
  std::thread sender = paced_sender(pair.client, 2'000, milliseconds(50), 40'000, stop);
  ConnectionStream stream = stream_on(pair.server, 10 << 10);
  std::size_t got = 0;
  read_all(stream, 40'000, &got);
  sender.join();
  EXPECT_FALSE(stream.too_slow());
  EXPECT_EQ(got, kHead.size() + 40'000);
}

// A client reading 1 kB every 50 ms (20 kB/s) an answer that must go at 100 KiB/s: the write
// is given up soon after its grace, though the client never stops reading for the timeout.
TEST(ConnectionStream, AnAnswerTakenTooSlowlyIsGivenUp) {
  SocketPair pair;
  std::atomic<bool> stop{false};
  std::thread reader([&] {
    char buffer[1000];
    while (!stop) {
      if (::recv(pair.client, buffer, sizeof buffer, MSG_DONTWAIT) == 0) return;
      std::this_thread::sleep_for(milliseconds(50));
    }
  });
  ConnectionStream stream = stream_on(pair.server, 100 << 10);
  const std::string piece(16 << 10, 'y');
  const auto t0 = Clock::now();
  std::size_t written = 0;
  while (written < (2u << 20)) {
    const ssize_t n = stream.write(piece.data(), piece.size());
    if (n <= 0) break;
    written += std::size_t(n);
  }
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  stop = true;
  reader.join();
  EXPECT_TRUE(stream.too_slow());
  EXPECT_LT(written, 1u << 20);
  EXPECT_LT(ms, 3000);
}

}  // namespace
