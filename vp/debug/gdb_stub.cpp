#include "gdb_stub.h"

#include <cstdio>

namespace vp {

namespace {

// PacketSize in qSupported: the largest packet gdb may send us (hex digits
// of memory written, 'G' data); replies are not bound by it.
constexpr size_t kPacketSize = 0x4000;
// Console output goes in 'O' packets of at most this many bytes of text.
constexpr size_t kConsoleChunk = 1024;

bool starts_with(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

std::string hex2(unsigned value) {
  char buf[4];
  std::snprintf(buf, sizeof buf, "%02x", value & 0xFFu);
  return buf;
}

std::string hex_number(uint64_t value) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%llx", static_cast<unsigned long long>(value));
  return buf;
}

// "ADDR,LEN" (and what follows after `end`, if given).
bool parse_address_length(const std::string& text, uint64_t& address, uint64_t& length,
                          size_t* end = nullptr) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos) return false;
  size_t stop = text.find_first_of(":;", comma + 1);
  if (stop == std::string::npos) stop = text.size();
  if (end) *end = stop;
  return rsp::parse_hex(std::string_view(text).substr(0, comma), address) &&
         rsp::parse_hex(std::string_view(text).substr(comma + 1, stop - comma - 1), length);
}

}  // namespace

GdbStub::GdbStub(GdbTarget& target, GdbConnection& connection)
    : target_(target), connection_(connection) {}

GdbStub::Resume GdbStub::stopped(const GdbStop& why) {
  last_stop_ = why;
  if (!attached_) return Resume::Detach;
  if (waiting_for_stop_) {
    if (!why.message.empty()) console(why.message);
    reply(stop_reply(why));
    waiting_for_stop_ = false;
  }
  resume_set_ = false;
  while (!resume_set_) {
    rsp::Decoder::Event e;
    if (!connection_.next(e)) {  // gdb has gone: the run goes on without it
      attached_ = false;
      return Resume::Detach;
    }
    switch (e.kind) {
      case rsp::Decoder::Kind::Packet:
        if (ack_mode_) connection_.send("+");
        serve(e.payload);
        break;
      case rsp::Decoder::Kind::BadChecksum:
        if (ack_mode_) connection_.send("-");
        break;
      case rsp::Decoder::Kind::Nak:
        if (!last_sent_.empty()) connection_.send(last_sent_);
        break;
      case rsp::Decoder::Kind::Ack:
      case rsp::Decoder::Kind::Interrupt:  // already stopped
        break;
    }
  }
  return resume_;
}

void GdbStub::ended(const GdbStop& why) {
  if (attached_ && waiting_for_stop_) {
    if (!why.message.empty()) console(why.message);
    reply(stop_reply(why));
    waiting_for_stop_ = false;
  }
  attached_ = false;
}

void GdbStub::reply(const std::string& payload) {
  last_sent_ = rsp::frame(payload);
  connection_.send(last_sent_);
}

void GdbStub::console(const std::string& text) {
  for (size_t at = 0; at < text.size(); at += kConsoleChunk)
    reply("O" + rsp::to_hex(std::string_view(text).substr(at, kConsoleChunk)));
}

std::string GdbStub::stop_reply(const GdbStop& why) const {
  switch (why.kind) {
    case GdbStop::Kind::Exited:
      return "W" + hex2(static_cast<unsigned>(why.exit_code));
    case GdbStop::Kind::Terminated:
      return "X" + hex2(static_cast<unsigned>(why.signal));
    case GdbStop::Kind::Watch: {
      const char* kind = why.watch == WatchKind::Write  ? "watch"
                         : why.watch == WatchKind::Read ? "rwatch"
                                                        : "awatch";
      return "T05" + std::string(kind) + ":" + hex_number(why.address) + ";thread:1;";
    }
    case GdbStop::Kind::Signal:
      break;
  }
  return "T" + hex2(static_cast<unsigned>(why.signal)) +
         (why.software_breakpoint ? "swbreak:;" : "") + "thread:1;";
}

void GdbStub::serve(const std::string& packet) {
  if (packet.empty()) return reply("");
  const std::string args = packet.substr(1);
  auto resume = [this](Resume r) {
    resume_ = r;
    resume_set_ = true;
    waiting_for_stop_ = r == Resume::Continue || r == Resume::Step;
  };
  switch (packet[0]) {
    case '?':
      return reply(stop_reply(last_stop_));
    case 'g':
      return reply(read_registers());
    case 'G':
      return reply(write_registers(args) ? "OK" : "E01");
    case 'p': {
      uint64_t n = 0;
      if (!rsp::parse_hex(args, n) || n >= target_.register_count()) return reply("E00");
      std::vector<uint8_t> bytes(target_.register_bytes(static_cast<unsigned>(n)));
      target_.read_register(static_cast<unsigned>(n), bytes.data());
      return reply(rsp::to_hex(bytes.data(), bytes.size()));
    }
    case 'P': {
      const size_t eq = args.find('=');
      uint64_t n = 0;
      std::vector<uint8_t> bytes;
      if (eq == std::string::npos || !rsp::parse_hex(args.substr(0, eq), n) ||
          n >= target_.register_count() || !rsp::from_hex(args.substr(eq + 1), bytes) ||
          bytes.size() != target_.register_bytes(static_cast<unsigned>(n)))
        return reply("E00");
      target_.write_register(static_cast<unsigned>(n), bytes.data());
      return reply("OK");
    }
    case 'm':
      return reply(memory_read(args));
    case 'M':
      return reply(memory_write(args, false));
    case 'X':
      return reply(memory_write(args, true));
    case 'Z':
    case 'z':
      return reply(breakpoint(packet, packet[0] == 'Z'));
    case 'c':
    case 'C':
      return resume(Resume::Continue);
    case 's':
    case 'S':
      return resume(Resume::Step);
    case 'D':
      reply("OK");
      attached_ = false;
      return resume(Resume::Detach);
    case 'k':  // no reply
      attached_ = false;
      return resume(Resume::Kill);
    case 'H':
    case 'T':
      return reply("OK");
    case 'v':
      if (starts_with(packet, "vCont?")) return reply("vCont;c;C;s;S");
      if (starts_with(packet, "vCont;")) {
        const std::string action = vcont(packet.substr(6));
        if (action == "s") return resume(Resume::Step);
        if (action == "c") return resume(Resume::Continue);
        return reply("E01");
      }
      if (starts_with(packet, "vKill")) {
        reply("OK");
        attached_ = false;
        return resume(Resume::Kill);
      }
      return reply("");  // vMustReplyEmpty and everything else
    case 'Q':
      if (packet == "QStartNoAckMode") {
        reply("OK");  // itself acknowledged; nothing after it is
        ack_mode_ = false;
        return;
      }
      return reply("");
    case 'q':
      return reply(query(packet));
    default:
      return reply("");
  }
}

std::string GdbStub::vcont(const std::string& args) {
  // Actions separated by ';', each "c", "s", "C sig", "S sig", with an
  // optional ":thread". One thread here: a step anywhere makes it a step.
  std::string chosen;
  size_t at = 0;
  while (at <= args.size()) {
    size_t end = args.find(';', at);
    if (end == std::string::npos) end = args.size();
    const std::string action = args.substr(at, end - at);
    if (!action.empty()) {
      const char a = action[0];
      if (a == 's' || a == 'S')
        chosen = "s";
      else if ((a == 'c' || a == 'C') && chosen.empty())
        chosen = "c";
      else if (a != 'c' && a != 'C')
        return "";
    }
    at = end + 1;
  }
  return chosen;
}

std::string GdbStub::read_registers() {
  std::string out;
  std::vector<uint8_t> bytes;
  for (unsigned n = 0; n < target_.register_count(); ++n) {
    bytes.assign(target_.register_bytes(n), 0);
    target_.read_register(n, bytes.data());
    out += rsp::to_hex(bytes.data(), bytes.size());
  }
  return out;
}

bool GdbStub::write_registers(const std::string& hex) {
  std::vector<uint8_t> bytes;
  if (!rsp::from_hex(hex, bytes)) return false;
  size_t at = 0;
  for (unsigned n = 0; n < target_.register_count() && at < bytes.size(); ++n) {
    const unsigned size = target_.register_bytes(n);
    if (at + size > bytes.size()) return false;
    target_.write_register(n, bytes.data() + at);
    at += size;
  }
  return true;
}

std::string GdbStub::memory_read(const std::string& args) {
  uint64_t address = 0, length = 0;
  if (!parse_address_length(args, address, length)) return "E01";
  if (length > kPacketSize) length = kPacketSize;  // gdb asks again for the rest
  std::vector<uint8_t> bytes(length);
  if (length && !target_.read_memory(address, bytes.data(), length)) return "E01";
  return rsp::to_hex(bytes.data(), bytes.size());
}

std::string GdbStub::memory_write(const std::string& args, bool binary) {
  uint64_t address = 0, length = 0;
  size_t colon = 0;
  if (!parse_address_length(args, address, length, &colon) || colon >= args.size() ||
      args[colon] != ':')
    return "E01";
  const std::string_view data = std::string_view(args).substr(colon + 1);
  std::string bytes;
  const bool ok = binary ? rsp::unescape(data, bytes) : rsp::from_hex(data, bytes);
  if (!ok || bytes.size() != length) return "E01";
  if (length == 0) return "OK";  // gdb's probe for X
  return target_.write_memory(address, reinterpret_cast<const uint8_t*>(bytes.data()), length)
             ? "OK"
             : "E01";
}

std::string GdbStub::breakpoint(const std::string& packet, bool on) {
  // Ztype,addr,kind: 0 software, 1 hardware (the ISS needs no patching:
  // both are the CPU's breakpoints); 2 write, 3 read, 4 access watchpoints.
  if (packet.size() < 3 || packet[2] != ',') return "E01";
  uint64_t address = 0, size = 0;
  if (!parse_address_length(packet.substr(3), address, size)) return "E01";
  switch (packet[1]) {
    case '0':
    case '1':
      return target_.set_breakpoint(address, on) ? "OK" : "E01";
    case '2':
      return target_.set_watchpoint(WatchKind::Write, address, size, on) ? "OK" : "E01";
    case '3':
      return target_.set_watchpoint(WatchKind::Read, address, size, on) ? "OK" : "E01";
    case '4':
      return target_.set_watchpoint(WatchKind::Access, address, size, on) ? "OK" : "E01";
    default:
      return "";
  }
}

std::string GdbStub::query(const std::string& packet) {
  if (starts_with(packet, "qSupported"))
    return "PacketSize=" + hex_number(kPacketSize) +
           ";QStartNoAckMode+;qXfer:features:read+;swbreak+;hwbreak+;vContSupported+";
  if (starts_with(packet, "qXfer:features:read:")) {
    // qXfer:features:read:ANNEX:OFFSET,LENGTH
    const std::string rest = packet.substr(20);
    const size_t colon = rest.find(':');
    uint64_t offset = 0, length = 0;
    if (colon == std::string::npos || !parse_address_length(rest.substr(colon + 1), offset, length))
      return "E00";
    if (rest.substr(0, colon) != "target.xml") return "E00";
    const std::string xml = target_.target_xml();
    if (offset >= xml.size()) return "l";
    const std::string part = xml.substr(offset, length);
    return (offset + part.size() >= xml.size() ? "l" : "m") + rsp::escape(part);
  }
  if (starts_with(packet, "qRcmd,")) {
    std::string command, output;
    if (!rsp::from_hex(packet.substr(6), command)) return "E01";
    const bool ok = target_.monitor(command, output);
    console(output);
    return ok ? "OK" : "E01";
  }
  if (packet == "qAttached") return "1";  // an existing process: detach, not kill, on quit
  if (packet == "qC") return "QC1";
  if (packet == "qfThreadInfo") return "m1";
  if (packet == "qsThreadInfo") return "l";
  if (starts_with(packet, "qSymbol")) return "OK";
  return "";
}

}  // namespace vp
