// The gdb stub's pieces: RSP framing (checksums, escapes, interrupts), the
// stub's replies to gdb's commands against a scripted target, and the
// platform target's monitor reading every register of every device by name.
#include <gtest/gtest.h>

#include <cstring>
#include <deque>
#include <map>

#include "vp/debug/gdb_stub.h"
#include "vp/debug/rsp.h"
#include "vp/kernel/frame_table.h"
#include "vp/periph/platform_map.h"
#include "vp/scenario/scenario.h"
#include "vp/top/platform.h"

using vp::rsp::Decoder;

TEST(Rsp, FramesWithTheSumOfThePayloadsBytesModulo256) {
  EXPECT_EQ(vp::rsp::frame("OK"), "$OK#9a");  // 'O' 0x4f + 'K' 0x4b = 0x9a
  EXPECT_EQ(vp::rsp::frame(""), "$#00");
  EXPECT_EQ(vp::rsp::frame("qSupported"), "$qSupported#37");
}

TEST(Rsp, DecodesPacketsAcrossReadsAndTellsInterruptsAndBadChecksumsApart) {
  Decoder d;
  std::vector<Decoder::Event> events;
  const std::string stream = "+$g#67\x03$m1000,4#8", rest = "e-$OK#00";
  d.feed(stream.data(), stream.size(), events);
  ASSERT_EQ(events.size(), 3u);  // the last packet is not whole yet
  EXPECT_EQ(events[0].kind, Decoder::Kind::Ack);
  EXPECT_EQ(events[1].kind, Decoder::Kind::Packet);
  EXPECT_EQ(events[1].payload, "g");
  EXPECT_EQ(events[2].kind, Decoder::Kind::Interrupt);
  d.feed(rest.data(), rest.size(), events);
  ASSERT_EQ(events.size(), 6u);
  EXPECT_EQ(events[3].kind, Decoder::Kind::Packet);
  EXPECT_EQ(events[3].payload, "m1000,4");
  EXPECT_EQ(events[4].kind, Decoder::Kind::Nak);
  EXPECT_EQ(events[5].kind, Decoder::Kind::BadChecksum);  // OK sums to 9a, not 00
}

TEST(Rsp, ABinaryPacketMayHoldHashAnd0x03EscapedOrNot) {
  // X data: '#' escaped as }\x03, and a raw 0x03 inside a packet is data, not an interrupt.
  const std::string data = std::string("a#b\x03}", 5);
  const std::string escaped = vp::rsp::escape(data);
  EXPECT_EQ(escaped, std::string("a}\x03"
                                 "b\x03}]",
                                 7));
  const std::string wire = vp::rsp::frame("X0,5:" + escaped);
  Decoder d;
  std::vector<Decoder::Event> events;
  d.feed(wire.data(), wire.size(), events);
  ASSERT_EQ(events.size(), 1u);
  ASSERT_EQ(events[0].kind, Decoder::Kind::Packet);
  std::string back;
  ASSERT_TRUE(vp::rsp::unescape(events[0].payload.substr(5), back));
  EXPECT_EQ(back, data);
}

TEST(Rsp, HexBothWays) {
  const uint8_t bytes[] = {0x00, 0x7f, 0xa5, 0xff};
  EXPECT_EQ(vp::rsp::to_hex(bytes, 4), "007fa5ff");
  std::vector<uint8_t> back;
  EXPECT_TRUE(vp::rsp::from_hex("007FA5ff", back));
  EXPECT_EQ(back, std::vector<uint8_t>(bytes, bytes + 4));
  EXPECT_FALSE(vp::rsp::from_hex("abc", back));
  EXPECT_FALSE(vp::rsp::from_hex("zz", back));
  uint64_t v = 0;
  EXPECT_TRUE(vp::rsp::parse_hex("43c00004", v));
  EXPECT_EQ(v, 0x43c00004u);
  EXPECT_FALSE(vp::rsp::parse_hex("", v));
}

namespace {

// Two 4-byte registers and an 8-byte one; 64 bytes of memory at 0x1000.
struct FakeTarget : vp::GdbTarget {
  uint32_t r[2] = {0x11223344u, 0};
  uint64_t d = 0x0102030405060708ull;
  uint8_t memory[64] = {};
  std::vector<std::string> log;
  std::string target_xml() const override { return std::string(3000, 'x') + "<end/>"; }
  unsigned register_count() const override { return 3; }
  unsigned register_bytes(unsigned n) const override { return n == 2 ? 8 : 4; }
  void read_register(unsigned n, uint8_t* out) override {
    if (n < 2)
      std::memcpy(out, &r[n], 4);
    else
      std::memcpy(out, &d, 8);
  }
  void write_register(unsigned n, const uint8_t* in) override {
    if (n < 2)
      std::memcpy(&r[n], in, 4);
    else
      std::memcpy(&d, in, 8);
  }
  bool read_memory(uint64_t a, uint8_t* out, size_t n) override {
    if (a < 0x1000 || a + n > 0x1040) return false;
    std::memcpy(out, memory + (a - 0x1000), n);
    return true;
  }
  bool write_memory(uint64_t a, const uint8_t* in, size_t n) override {
    if (a < 0x1000 || a + n > 0x1040) return false;
    std::memcpy(memory + (a - 0x1000), in, n);
    return true;
  }
  bool set_breakpoint(uint64_t a, bool on) override {
    log.push_back((on ? "break " : "unbreak ") + std::to_string(a));
    return true;
  }
  bool set_watchpoint(vp::WatchKind k, uint64_t a, uint64_t n, bool on) override {
    log.push_back((on ? "watch " : "unwatch ") + std::to_string(static_cast<int>(k)) + " " +
                  std::to_string(a) + " " + std::to_string(n));
    return true;
  }
  bool monitor(const std::string& command, std::string& output) override {
    output = "you said " + command + "\n";
    return command != "fail";
  }
};

// gdb's side: packets queued in, the stub's bytes collected.
struct FakeConnection : vp::GdbConnection {
  std::deque<Decoder::Event> in;
  std::string out;
  void packet(const std::string& p) { in.push_back({Decoder::Kind::Packet, p}); }
  bool next(Decoder::Event& e) override {
    if (in.empty()) return false;
    e = in.front();
    in.pop_front();
    return true;
  }
  void send(const std::string& bytes) override { out += bytes; }
  // The replies' payloads, acknowledgements dropped.
  std::vector<std::string> replies() const {
    std::vector<std::string> r;
    Decoder d;
    std::vector<Decoder::Event> events;
    d.feed(out.data(), out.size(), events);
    for (auto& e : events)
      if (e.kind == Decoder::Kind::Packet) r.push_back(e.payload);
    return r;
  }
};

}  // namespace

TEST(GdbStub, AnswersTheCommandsOfABareMetalSession) {
  FakeTarget t;
  FakeConnection c;
  vp::GdbStub stub(t, c);
  c.packet("qSupported:multiprocess+;swbreak+");
  c.packet("QStartNoAckMode");
  c.packet("?");
  c.packet("g");
  c.packet("p2");
  c.packet("p3");           // no such register
  c.packet("P1=efbeadde");  // r[1] = 0xdeadbeef
  c.packet("M1004,4:01020304");
  c.packet("m1002,4");
  c.packet(
      "X1010,3:a}\x03"
      "b");  // 'a' '#' 'b'
  c.packet("m1010,3");
  c.packet("m2000,4");  // outside memory
  c.packet("Z0,1234,4");
  c.packet("Z2,1000,8");
  c.packet("z3,1000,4");
  c.packet("qRcmd," + vp::rsp::to_hex("regs dma"));
  c.packet("qRcmd," + vp::rsp::to_hex("fail"));
  c.packet("qXfer:features:read:target.xml:0,1000");
  c.packet("qXfer:features:read:target.xml:1000,ffff");
  c.packet("vMustReplyEmpty");
  c.packet("vCont?");
  c.packet("vCont;s:1;c");
  vp::GdbStop start;
  EXPECT_EQ(stub.stopped(start), vp::GdbStub::Resume::Step);
  EXPECT_EQ(t.r[1], 0xdeadbeefu);
  EXPECT_EQ(t.memory[4], 1);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(t.memory + 0x10), 3), "a#b");
  EXPECT_EQ(t.log, (std::vector<std::string>{"break 4660", "watch 0 4096 8", "unwatch 1 4096 4"}));
  const std::vector<std::string> r = c.replies();
  const std::vector<std::string> expected = {
      "PacketSize=4000;QStartNoAckMode+;qXfer:features:read+;swbreak+;hwbreak+;vContSupported+",
      "OK",
      "T05thread:1;",
      "4433221100000000"
      "0807060504030201",
      "0807060504030201",
      "E00",
      "OK",
      "OK",
      "00000102",
      "OK",
      "612362",
      "E01",
      "OK",
      "OK",
      "OK",
      "O" + vp::rsp::to_hex("you said regs dma\n"),
      "OK",
      "O" + vp::rsp::to_hex("you said fail\n"),
      "E01"};
  ASSERT_EQ(r.size(), 23u);
  for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(r[i], expected[i]) << "reply " << i;
  // The description (3,006 bytes) in the first 4,096 asked for: 'l', the last part.
  EXPECT_EQ(r[19], "l" + t.target_xml());
  EXPECT_EQ(r[20], "l");
  EXPECT_EQ(r[21], "");
  EXPECT_EQ(r[22], "vCont;c;C;s;S");
  // Acknowledgements: a '+' for each packet up to QStartNoAckMode, none after.
  const std::string acked = "+" + vp::rsp::frame(expected[0]) + "+" + vp::rsp::frame("OK") +
                            vp::rsp::frame("T05thread:1;");
  EXPECT_EQ(c.out.substr(0, acked.size()), acked);
}

TEST(GdbStub, TellsWhyItStoppedWhenGdbIsWaitingAndEndsWithTheExitCode) {
  FakeTarget t;
  FakeConnection c;
  vp::GdbStub stub(t, c);
  c.packet("c");
  EXPECT_EQ(stub.stopped(vp::GdbStop{}), vp::GdbStub::Resume::Continue);  // gdb asked nothing
  vp::GdbStop watch;
  watch.kind = vp::GdbStop::Kind::Watch;
  watch.watch = vp::WatchKind::Access;
  watch.address = 0x9100010;
  watch.message = "dma wrote\n";
  c.packet("s");
  EXPECT_EQ(stub.stopped(watch), vp::GdbStub::Resume::Step);
  vp::GdbStop bp;
  bp.software_breakpoint = true;
  c.packet("c");
  EXPECT_EQ(stub.stopped(bp), vp::GdbStub::Resume::Continue);
  vp::GdbStop exit;
  exit.kind = vp::GdbStop::Kind::Exited;
  exit.exit_code = 3;
  stub.ended(exit);
  EXPECT_FALSE(stub.attached());
  EXPECT_EQ(c.replies(), (std::vector<std::string>{"O" + vp::rsp::to_hex("dma wrote\n"),
                                                   "T05awatch:9100010;thread:1;",
                                                   "T05swbreak:;thread:1;", "W03"}));
}

TEST(GdbStub, AConnectionThatEndsIsADetachAndKillIsAKill) {
  FakeTarget t;
  {
    FakeConnection c;
    vp::GdbStub stub(t, c);
    EXPECT_EQ(stub.stopped(vp::GdbStop{}), vp::GdbStub::Resume::Detach);
    EXPECT_FALSE(stub.attached());
  }
  {
    FakeConnection c;
    vp::GdbStub stub(t, c);
    c.packet("k");
    EXPECT_EQ(stub.stopped(vp::GdbStop{}), vp::GdbStub::Resume::Kill);
  }
  {
    FakeConnection c;
    vp::GdbStub stub(t, c);
    c.packet("D");
    EXPECT_EQ(stub.stopped(vp::GdbStop{}), vp::GdbStub::Resume::Detach);
    EXPECT_EQ(c.replies(), std::vector<std::string>{"OK"});
  }
}

namespace {

// Every register of every device of a platform, read by name through the
// monitor, equals a debug read of it; names that do not exist are refused.
void check_every_register(const std::vector<std::string>& enable) {
  std::vector<std::string> overrides;
  for (const std::string& key : enable) overrides.push_back(key + ".enabled=true");
  const vp::Scenario s = vp::config::load_scenario(
      std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_hello.yaml", overrides);
  vp::StatsRegistry stats;
  vp::Tracer tracer;
  vp::FrameTable frames(tracer);
  vp::Platform platform("top", s, stats, tracer, frames);
  const auto devices = platform.devices();
  ASSERT_EQ(devices.size(), 5 + enable.size());
  // Elaborated (the sockets' bindings complete), the firmware not yet run far.
  sc_core::sc_start(sc_core::SC_ZERO_TIME);
  vp::GdbServer server(0, *platform.cpu, platform.bus, devices, platform.masters_on_ports());
  size_t checked = 0;
  for (const auto& [name, device] : devices) {
    vp::RegisterBank& bank = device->registers();
    std::string regs;
    ASSERT_TRUE(server.monitor("regs " + name, regs)) << regs;
    for (size_t i = 0; i < bank.entries(); ++i) {
      const vp::RegisterInfo& r = bank.table()[i];
      for (uint32_t k = 0; k < r.count; ++k) {
        const uint32_t offset = r.offset + k * r.stride;
        // A value no reset gives, so a wrong register cannot read the same.
        bank.set(offset, 0xA5000000u ^ static_cast<uint32_t>(checked));
        uint32_t expected = 0;
        const bool readable = bank.peek(offset, expected);  // write-only: false
        if (!readable) expected = bank.get(offset);
        const std::string reg =
            r.count > 1 ? std::string(r.name) + "[" + std::to_string(k) + "]" : std::string(r.name);
        std::string out;
        ASSERT_TRUE(server.monitor("reg " + name + "." + reg, out)) << out;
        char value[16];
        std::snprintf(value, sizeof value, "0x%08x", expected);
        EXPECT_EQ(out, name + "." + reg + " = " + value +
                           (readable ? "\n" : " (write-only: the value last written)\n"));
        // The same register through gdb's memory read (m): the CPU's debug transport.
        uint8_t bytes[4];
        ASSERT_TRUE(server.read_memory(vp::device_window(name).base + offset, bytes, 4)) << reg;
        uint32_t through_bus = 0;
        std::memcpy(&through_bus, bytes, 4);
        EXPECT_EQ(through_bus, readable ? expected : 0u) << name << "." << reg;
        EXPECT_NE(regs.find(reg), std::string::npos) << name << ": regs lacks " << reg;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100u);
  std::string out;
  EXPECT_FALSE(server.monitor("reg nowhere.CR", out));
  EXPECT_EQ(out, "no device 'nowhere' in this platform (monitor devices lists them)\n");
  EXPECT_FALSE(server.monitor("reg uart.NOPE", out));
  EXPECT_EQ(out, "uart has no register 'NOPE' (monitor regs uart lists them)\n");
  EXPECT_FALSE(server.monitor("reg gic.NOPE[", out));
  EXPECT_FALSE(server.monitor("frobnicate", out));
  EXPECT_TRUE(server.monitor("devices", out));
  for (const auto& [name, device] : devices)
    EXPECT_NE(out.find(name + " at 0x"), std::string::npos);
}

}  // namespace

TEST(GdbMonitor, ReadsEveryRegisterOfTheCorrelatorPlatformByName) {
  check_every_register({"platform.vdma", "platform.dma", "ips.fast_brief", "ips.correlator"});
}

TEST(GdbMonitor, ReadsEveryRegisterOfTheHoofrPlatformByName) {
  check_every_register({"platform.vdma", "platform.depth_vdma", "platform.dma", "ips.hoofr_extract",
                        "ips.hoofr_match"});
}
