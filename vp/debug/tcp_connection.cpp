#include "tcp_connection.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace vp {

namespace {
std::string system_error(const std::string& what) {
  return what + ": " + std::strerror(errno);
}
}  // namespace

TcpGdbConnection::TcpGdbConnection(uint16_t port) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error(system_error("gdb: cannot open a socket"));
  const int yes = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = htons(port);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(listen_fd_, 1) != 0) {
    const std::string why = system_error("gdb: cannot listen on 127.0.0.1:" + std::to_string(port));
    ::close(listen_fd_);
    throw std::runtime_error(why);
  }
  socklen_t length = sizeof address;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
}

TcpGdbConnection::~TcpGdbConnection() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);  // the reader sees the end of the stream
  if (reader_.joinable()) reader_.join();
  if (fd_ >= 0) ::close(fd_);
  if (listen_fd_ >= 0) ::close(listen_fd_);
}

void TcpGdbConnection::accept(const std::function<bool()>& cancelled) {
  while (true) {
    pollfd p{listen_fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, 200);
    if (ready < 0 && errno != EINTR) throw std::runtime_error(system_error("gdb: poll"));
    if (cancelled && cancelled())
      throw std::runtime_error("gdb: interrupted while waiting for a debugger on port " +
                               std::to_string(port_));
    if (ready > 0) break;
  }
  fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(system_error("gdb: accept"));
  const int yes = 1;  // each reply is a small packet gdb waits for
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
  ::close(listen_fd_);  // one client
  listen_fd_ = -1;
  reader_ = std::thread([this] { read_loop(); });
}

void TcpGdbConnection::read_loop() {
  rsp::Decoder decoder;
  std::vector<rsp::Decoder::Event> decoded;
  char buffer[4096];
  while (true) {
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    decoded.clear();
    decoder.feed(buffer, static_cast<size_t>(n), decoded);
    for (auto& e : decoded) {
      if (e.kind == rsp::Decoder::Kind::Interrupt && on_interrupt) on_interrupt();
      std::lock_guard<std::mutex> lock(mutex_);
      events_.push_back(std::move(e));
    }
    arrived_.notify_one();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  arrived_.notify_one();
}

bool TcpGdbConnection::next(rsp::Decoder::Event& event) {
  std::unique_lock<std::mutex> lock(mutex_);
  arrived_.wait(lock, [this] { return !events_.empty() || closed_; });
  if (events_.empty()) return false;
  event = std::move(events_.front());
  events_.pop_front();
  return true;
}

void TcpGdbConnection::send(const std::string& bytes) {
  size_t sent = 0;
  while (fd_ >= 0 && sent < bytes.size()) {
    // MSG_NOSIGNAL: a debugger that has gone is a detach, not a SIGPIPE.
    const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the reader sees the end and next() says so
    sent += static_cast<size_t>(n);
  }
}

}  // namespace vp
