// A GDB remote stub: the Remote Serial Protocol's commands (gdb's manual,
// Appendix E) a bare-metal session needs, over a GdbConnection, against a
// GdbTarget. Transport (sockets), protocol (here) and the platform (the
// target) are separate pieces; this one has no SystemC in it.
//
// Served: qSupported (PacketSize, QStartNoAckMode, qXfer:features:read,
// swbreak, hwbreak, vContSupported), QStartNoAckMode, qXfer:features:read
// (the target's XML), ?, g/G, p/P, m/M/X, Z0-Z4/z0-z4, c, s, C, S, vCont
// (c, s), vCont?, D, k, qRcmd (monitor), qAttached, qC, qfThreadInfo,
// qsThreadInfo, Hg/Hc, T, vMustReplyEmpty; anything else gets the empty
// reply gdb reads as "not supported".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rsp.h"

namespace vp {

enum class WatchKind { Write, Read, Access };  // Z2, Z3, Z4

// What gdb drives. Registers are numbered as the target description
// declares them (regnum), each `register_bytes(n)` bytes in target order.
class GdbTarget {
 public:
  virtual ~GdbTarget() = default;
  virtual std::string target_xml() const = 0;
  virtual unsigned register_count() const = 0;
  virtual unsigned register_bytes(unsigned n) const = 0;
  virtual void read_register(unsigned n, uint8_t* out) = 0;
  virtual void write_register(unsigned n, const uint8_t* in) = 0;
  // False if any byte is not accessible (gdb then says "Cannot access memory").
  virtual bool read_memory(uint64_t address, uint8_t* out, size_t length) = 0;
  virtual bool write_memory(uint64_t address, const uint8_t* in, size_t length) = 0;
  virtual bool set_breakpoint(uint64_t address, bool on) = 0;
  virtual bool set_watchpoint(WatchKind kind, uint64_t address, uint64_t length, bool on) = 0;
  // A monitor command's output (shown by gdb as it is); false: an error, the output says why.
  virtual bool monitor(const std::string& command, std::string& output) = 0;
};

// Bytes to and from gdb, decoded (rsp::Decoder). next() blocks until an
// event arrives; false when gdb has gone (end of stream).
class GdbConnection {
 public:
  virtual ~GdbConnection() = default;
  virtual bool next(rsp::Decoder::Event& event) = 0;
  virtual void send(const std::string& bytes) = 0;
};

// Why the target stopped, as a stop reply tells gdb.
struct GdbStop {
  enum class Kind { Signal, Watch, Exited, Terminated };
  Kind kind = Kind::Signal;
  int signal = 5;  // SIGTRAP; 2 (SIGINT) for an interrupt
  bool software_breakpoint = false;
  WatchKind watch = WatchKind::Write;
  uint64_t address = 0;  // Watch: the data address
  int exit_code = 0;     // Exited
  std::string message;   // sent first as console output ('O' packet), if any
};

class GdbStub {
 public:
  enum class Resume { Continue, Step, Detach, Kill };

  GdbStub(GdbTarget& target, GdbConnection& connection);

  // The target has stopped: tells gdb why if it is waiting for a stop
  // reply, then serves its commands until one resumes the target. A lost
  // connection is a Detach.
  Resume stopped(const GdbStop& why);
  // The run is over: tells gdb (W or X) if it is waiting for a reply.
  void ended(const GdbStop& why);
  bool attached() const { return attached_; }

 private:
  // Serves one packet; sets resume_ when it resumes the target.
  void serve(const std::string& packet);
  void reply(const std::string& payload);
  void console(const std::string& text);  // an 'O' packet
  std::string stop_reply(const GdbStop& why) const;
  std::string read_registers();
  bool write_registers(const std::string& hex);
  std::string query(const std::string& packet);
  std::string breakpoint(const std::string& packet, bool on);
  std::string memory_read(const std::string& args);
  std::string memory_write(const std::string& args, bool binary);
  std::string vcont(const std::string& args);

  GdbTarget& target_;
  GdbConnection& connection_;
  bool ack_mode_ = true;
  bool attached_ = true;
  bool waiting_for_stop_ = false;  // gdb resumed the target and waits for a stop reply
  bool resume_set_ = false;
  Resume resume_ = Resume::Continue;
  GdbStop last_stop_;
  std::string last_sent_;
};

}  // namespace vp
