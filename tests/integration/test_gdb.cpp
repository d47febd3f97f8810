// gdb-multiarch against a firmware on the platform, as a firmware engineer
// drives it: `slamvp run SCENARIO --gdb PORT` waits halted, gdb's batch mode
// breaks, steps, reads globals and device registers, watches a DMA's write
// to DDR, and the run's outputs are those of a run without gdb.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/support/process.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kScenarios = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/";
const std::string kFirmware = std::string(SLAMVP_FIRMWARE_DIR) + "/";

// A loopback port nobody listens on now (the kernel's pick).
int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(fd);
  return ntohs(a.sin_port);
}

struct Session {
  test::ProcessResult slamvp, gdb;
};

// slamvp waiting with --gdb, and gdb-multiarch --batch running `commands`
// against it (gdb retries the connection until slamvp listens).
Session debug(const std::string& scenario, const std::string& elf, const std::string& out,
              const std::vector<std::string>& commands) {
  const std::string port = std::to_string(free_port());
  Session s;
  std::thread platform([&] {
    s.slamvp = test::run_process(
        {SLAMVP_BINARY, "run", kScenarios + scenario, "--out", out, "-q", "--gdb", port});
  });
  std::vector<std::string> argv = {SLAMVP_GDB, "--batch",
                                   "-nx",      kFirmware + elf,
                                   "-ex",      "set tcp connect-timeout 60",
                                   "-ex",      "target remote :" + port};
  for (const std::string& c : commands) {
    argv.push_back("-ex");
    argv.push_back(c);
  }
  s.gdb = test::run_process(argv);
  platform.join();
  return s;
}

// Every output file of `reference` is in `run` with the same bytes, but
// metrics.json's host figures and the resolved scenario's gdb_port.
void expect_same_outputs(const std::string& reference, const std::string& run) {
  size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(reference)) {
    if (!entry.is_regular_file()) continue;
    const fs::path rel = fs::relative(entry.path(), reference);
    ASSERT_TRUE(fs::exists(fs::path(run) / rel)) << rel;
    std::string a = test::read_file(entry.path().string());
    std::string b = test::read_file((fs::path(run) / rel).string());
    if (rel == "metrics.json") {
      json ja = json::parse(a), jb = json::parse(b);
      ja.erase("host");
      jb.erase("host");
      EXPECT_EQ(ja, jb);
      ++files;
      continue;
    }
    if (rel == "scenario.resolved.yaml") {
      const size_t at = b.find("gdb_port: ");
      ASSERT_NE(at, std::string::npos);
      b.replace(at, b.find(' ', at + 10) - at, "gdb_port: 0");
    }
    EXPECT_EQ(a, b) << rel;
    ++files;
  }
  EXPECT_GE(files, 5u);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string vp_hex(const std::string& text) {
  std::string out;
  char b[3];
  for (unsigned char c : text) {
    std::snprintf(b, sizeof b, "%02x", c);
    out += b;
  }
  return out;
}

}  // namespace

TEST(Gdb, ABatchSessionBreaksStepsReadsWatchesADmaWriteAndChangesNoOutput) {
  const std::string dir = test::fresh_directory("gdb-dma");
  const auto reference = test::run_process(
      {SLAMVP_BINARY, "run", kScenarios + "dma_loopback.yaml", "--out", dir + "/reference", "-q"});
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const Session s = debug(
      "dma_loopback.yaml", "dma_test.elf", dir + "/debugged",
      {"break trace_begin", "continue", "next", "print ioc_count", "monitor reg dma.S2MM_DMASR",
       "watch *(unsigned int *)0x09100010", "continue", "delete", "continue"});
  ASSERT_EQ(s.slamvp.exit_code, 0) << s.slamvp.err;
  // gdb prints the stub's console output (monitor, O packets) on stderr.
  const std::string g = s.gdb.out + s.gdb.err;
  // Halted at the first instruction, then at the breakpoint, then one line on.
  EXPECT_TRUE(contains(g, "_start () at ")) << g;
  EXPECT_TRUE(contains(g, "Breakpoint 1, trace_begin (id=id@entry=1")) << g;
  EXPECT_TRUE(contains(g, "\n15\t")) << g;    // `next`: trace.c's next line
  EXPECT_TRUE(contains(g, "$1 = 0\n")) << g;  // no DMA interrupt has come yet
  // Halted after reset with scatter-gather built in: DMASR.Halted (bit 0) and SGIncld (bit 3).
  EXPECT_TRUE(contains(g, "dma.S2MM_DMASR = 0x00000009\n")) << g;
  // The DMA's S2MM write of the destination's first burst, seen at the
  // interconnect; the value is the source pattern's bytes 16-19: i * 7 + (i >> 8).
  EXPECT_TRUE(contains(g, "slamvp: dma wrote ")) << g;
  EXPECT_TRUE(contains(g,
                       "Hardware watchpoint 2: *(unsigned int *)0x09100010\n\nOld value = 0\n"
                       "New value = " +
                           std::to_string(0x857E7770u)))
      << g;
  EXPECT_TRUE(contains(g, "[Inferior 1 (Remote target) exited normally]")) << g;
  EXPECT_TRUE(contains(s.slamvp.err, "slamvp: gdb: waiting for a debugger on 127.0.0.1:"));
  expect_same_outputs(dir + "/reference", dir + "/debugged");
}

TEST(Gdb, TenThousandSingleStepsKeepTheInstructionCountAndTheTimeExact) {
  const std::string dir = test::fresh_directory("gdb-steps");
  const auto reference = test::run_process(
      {SLAMVP_BINARY, "run", kScenarios + "cpu_selftest.yaml", "--out", dir + "/reference", "-q"});
  ASSERT_EQ(reference.exit_code, 0) << reference.err;
  const Session s = debug("cpu_selftest.yaml", "selftest.elf", dir + "/debugged",
                          {"stepi 10000", "monitor time", "continue"});
  ASSERT_EQ(s.slamvp.exit_code, 0) << s.slamvp.err;
  // At least 10,000 instructions (a step over a Thumb IT instruction runs its block too).
  // gdb prints the stub's console output (monitor, O packets) on stderr.
  const std::string g = s.gdb.out + s.gdb.err;
  const size_t at = g.find(", SystemC time ");
  ASSERT_NE(at, std::string::npos) << g;
  const size_t count_at = g.find(", ", at + 1) + 2;
  EXPECT_GE(std::stoull(g.substr(count_at)), 10000u) << g;
  EXPECT_TRUE(contains(g, "[Inferior 1 (Remote target) exited normally]")) << g;
  expect_same_outputs(dir + "/reference", dir + "/debugged");
}

TEST(Gdb, KillEndsTheRunAsAFailureWithPartialOutputs) {
  const std::string dir = test::fresh_directory("gdb-kill");
  const Session s =
      debug("cpu_hello.yaml", "hello.elf", dir + "/run", {"break main", "continue", "kill"});
  EXPECT_EQ(s.slamvp.exit_code, 1);
  EXPECT_TRUE(contains(s.slamvp.err, "slamvp/gdb: the debugger killed the run at "))
      << s.slamvp.err;
  EXPECT_FALSE(fs::exists(dir + "/run"));
  EXPECT_TRUE(fs::exists(dir + "/run.failed/error.txt"));
}

TEST(Gdb, APortInUseOutOfRangeOrWithoutACpuIsRefusedBeforeTheRun) {
  const std::string dir = test::fresh_directory("gdb-bad");
  // In use: an error naming the key, the port and the reason.
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(fd, 1), 0);
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  const std::string port = std::to_string(ntohs(a.sin_port));
  const auto used = test::run_process({SLAMVP_BINARY, "run", kScenarios + "cpu_hello.yaml", "--out",
                                       dir + "/used", "-q", "--gdb", port});
  ::close(fd);
  EXPECT_EQ(used.exit_code, 1);
  EXPECT_TRUE(contains(used.err, "platform.cpu.gdb_port: gdb: cannot listen on 127.0.0.1:" + port +
                                     ": Address already in use"))
      << used.err;
  const auto range = test::run_process({SLAMVP_BINARY, "run", kScenarios + "cpu_hello.yaml",
                                        "--out", dir + "/range", "--gdb", "70000"});
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_TRUE(contains(range.err, "platform.cpu.gdb_port")) << range.err;
  const auto no_cpu = test::run_process({SLAMVP_BINARY, "run", kScenarios + "ddr_rowhit.yaml",
                                         "--out", dir + "/nocpu", "--gdb", "3333"});
  EXPECT_EQ(no_cpu.exit_code, 2);
  EXPECT_TRUE(contains(no_cpu.err, "platform.cpu.gdb_port: a debugger needs a CPU")) << no_cpu.err;
}

namespace {

// A bare RSP client: what gdb sends, byte for byte, without gdb.
class RspClient {
 public:
  explicit RspClient(int port) {
    for (int attempt = 0; attempt < 600 && fd_ < 0; ++attempt) {  // slamvp starts up
      const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      a.sin_port = htons(static_cast<uint16_t>(port));
      if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
        fd_ = fd;
      } else {
        ::close(fd);
        ::usleep(50000);
      }
    }
  }
  ~RspClient() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool connected() const { return fd_ >= 0; }
  void send_raw(const std::string& bytes) { (void)!::write(fd_, bytes.data(), bytes.size()); }
  void packet(const std::string& payload) {
    unsigned sum = 0;
    for (char c : payload) sum += static_cast<unsigned char>(c);
    char cs[3];
    std::snprintf(cs, sizeof cs, "%02x", sum & 0xFF);
    send_raw("$" + payload + "#" + cs);
  }
  // The next packet's payload (acks skipped).
  std::string reply() {
    std::string payload;
    char c = 0;
    while (::read(fd_, &c, 1) == 1 && c != '$') {
    }
    while (::read(fd_, &c, 1) == 1 && c != '#') payload.push_back(c);
    char cs[2];
    (void)!::read(fd_, cs, 2);
    return payload;
  }

 private:
  int fd_ = -1;
};

}  // namespace

// gdb's Ctrl-C is a bare 0x03 while the target runs: the CPU stops (SIGINT
// in the stop reply) wherever it is, and the session goes on from there.
TEST(Gdb, AnInterruptByteStopsARunningCpuAndKillEndsTheRun) {
  const std::string dir = test::fresh_directory("gdb-interrupt");
  const int port = free_port();
  test::ProcessResult slamvp;
  std::thread platform([&] {
    slamvp = test::run_process({SLAMVP_BINARY, "run", kScenarios + "cpu_compute.yaml", "--out",
                                dir + "/run", "-q", "--gdb", std::to_string(port), "--set",
                                "software.compute.rounds=1000000000"});
  });
  {
    RspClient gdb(port);
    ASSERT_TRUE(gdb.connected());
    gdb.packet("QStartNoAckMode");
    EXPECT_EQ(gdb.reply(), "OK");
    gdb.packet("?");
    EXPECT_EQ(gdb.reply(), "T05thread:1;");  // halted at the first instruction
    gdb.packet("c");
    ::usleep(300000);  // running: ~10^8 instructions a second
    gdb.send_raw("\x03");
    EXPECT_EQ(gdb.reply(), "T02thread:1;");
    gdb.packet("qRcmd," + vp_hex("time"));
    const std::string out = gdb.reply();  // an O packet: CPU time ..., N instructions
    EXPECT_EQ(out[0], 'O');
    EXPECT_EQ(gdb.reply(), "OK");
    gdb.packet("k");
  }
  platform.join();
  EXPECT_EQ(slamvp.exit_code, 1);
  EXPECT_TRUE(contains(slamvp.err, "the debugger killed the run")) << slamvp.err;
}
