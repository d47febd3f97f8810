// The gdb stub's transport: a TCP server on the loopback interface (a
// debugger on this host only: the stub can read and write all of the
// platform's memory). One client; a reader thread decodes what it sends
// (rsp::Decoder) into a queue, and reports each interrupt request (0x03,
// gdb's Ctrl-C) as it arrives, while the target runs.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "gdb_stub.h"

namespace vp {

class TcpGdbConnection : public GdbConnection {
 public:
  // Listens on 127.0.0.1:port (0: a free port, see port()); throws
  // std::runtime_error naming the port if it cannot.
  explicit TcpGdbConnection(uint16_t port);
  ~TcpGdbConnection() override;
  TcpGdbConnection(const TcpGdbConnection&) = delete;
  TcpGdbConnection& operator=(const TcpGdbConnection&) = delete;

  uint16_t port() const { return port_; }
  // Waits for gdb to connect. `cancelled` is asked every 200 ms (a signal
  // to slamvp); true ends the wait with an exception.
  void accept(const std::function<bool()>& cancelled);
  bool connected() const { return fd_ >= 0; }

  bool next(rsp::Decoder::Event& event) override;
  void send(const std::string& bytes) override;

  // Called on the reader thread for each interrupt request.
  std::function<void()> on_interrupt;

 private:
  void read_loop();

  uint16_t port_ = 0;
  int listen_fd_ = -1;
  int fd_ = -1;
  std::thread reader_;
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::deque<rsp::Decoder::Event> events_;
  bool closed_ = false;  // the client has gone (or the stream failed)
};

}  // namespace vp
