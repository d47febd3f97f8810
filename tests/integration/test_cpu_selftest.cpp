// The firmware self-test, checked from the host: the results it leaves in
// memory (symbols/selftest_results.bin) are recomputed here with the same
// inputs and IEEE operations, and compared bit for bit; its interrupt latency
// is held to the bound the CPU's parameters give.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "sw/apps/selftest/results.h"
#include "tests/support/process.h"
#include "vp/scenario/scenario.h"

namespace {

struct Xorshift32 {
  uint32_t state = SELFTEST_SEED;
  uint32_t next() {
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return state;
  }
};

uint32_t float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

uint64_t double_bits(double d) {
  uint64_t u;
  std::memcpy(&u, &d, sizeof u);
  return u;
}

uint64_t words(const uint32_t w[2]) {
  return (static_cast<uint64_t>(w[1]) << 32) | w[0];
}

}  // namespace

TEST(CpuSelftest, EveryCheckPassesAndItsResultsMatchTheHost) {
  const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_selftest.yaml";
  const std::string dir = test::fresh_directory("cpu-selftest");
  const auto r =
      test::run_process({SLAMVP_BINARY, "run", scenario, "--out", dir + "/run", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json m = nlohmann::json::parse(test::read_file(dir + "/run/metrics.json"));
  EXPECT_EQ(m["end_reason"], "firmware_exit");
  EXPECT_EQ(m["cpu"]["exit_code"], 0);
  EXPECT_GT(m["cpu"]["idle_fraction"].get<double>(), 0.0);  // it slept in WFI
  const std::string console = test::read_file(dir + "/run/console.log");
  for (const char* check : {"float", "neon", "timer", "timer_irq", "wfi", "nested", "mmio"})
    EXPECT_NE(console.find(std::string("selftest: ") + check + " passed\n"), std::string::npos)
        << console;
  EXPECT_NE(console.find("selftest: 7/7 checks passed\n"), std::string::npos) << console;

  // The results, from memory.
  const std::string bytes = test::read_file(dir + "/run/symbols/selftest_results.bin");
  selftest_results res;
  ASSERT_EQ(bytes.size(), sizeof res);
  std::memcpy(&res, bytes.data(), sizeof res);
  EXPECT_EQ(res.magic, SELFTEST_MAGIC);
  EXPECT_EQ(res.checks, static_cast<uint32_t>(CHECK_COUNT));
  EXPECT_EQ(res.passed, (1u << CHECK_COUNT) - 1);

  // Float: the same Newton steps in host doubles, and a correctly rounded sqrt.
  double x = 1.0;
  for (int i = 0; i < 6; ++i) x = (x + 2.0 / x) / 2.0;
  EXPECT_EQ(words(res.newton_sqrt2), double_bits(x));
  EXPECT_EQ(words(res.vsqrt2), double_bits(std::sqrt(2.0)));

  // NEON: the same pseudo-random descriptors and vectors.
  Xorshift32 rng;
  uint32_t da[SELFTEST_PAIRS][SELFTEST_DESCRIPTOR_WORDS],
      db[SELFTEST_PAIRS][SELFTEST_DESCRIPTOR_WORDS];
  for (unsigned p = 0; p < SELFTEST_PAIRS; ++p) {
    for (uint32_t& w : da[p]) w = rng.next();
    for (uint32_t& w : db[p]) w = rng.next();
  }
  float va[8][4], vb[8][4];
  for (auto& k : va)
    for (float& v : k) v = static_cast<float>(rng.next() >> 8) * (1.0f / 16777216.0f);
  for (auto& k : vb)
    for (float& v : k) v = static_cast<float>(rng.next() >> 8) * (1.0f / 16777216.0f);
  for (unsigned p = 0; p < SELFTEST_PAIRS; ++p) {
    uint32_t distance = 0;
    for (unsigned w = 0; w < SELFTEST_DESCRIPTOR_WORDS; ++w)
      distance += static_cast<uint32_t>(__builtin_popcount(da[p][w] ^ db[p][w]));
    EXPECT_EQ(res.hamming_neon[p], distance) << "pair " << p;
    EXPECT_EQ(res.hamming_scalar[p], distance) << "pair " << p;
  }
  for (unsigned l = 0; l < 4; ++l) {
    float acc = 0.0f;  // VMLA rounds the product, then the sum
    for (unsigned k = 0; k < 8; ++k) {
      const float product = va[k][l] * vb[k][l];
      acc = acc + product;
    }
    EXPECT_EQ(res.mla_f32[l], float_bits(acc)) << "lane " << l;
  }

  // Interrupts: one quantum of the CPU in timer ticks bounds the latency.
  const vp::Scenario s = vp::config::load_scenario(scenario);
  const double quantum_ticks = static_cast<double>(s.platform.cpu.quantum_instructions) *
                               s.platform.cpu.cpi / 2.0;  // PERIPHCLK = CPU clock / 2
  EXPECT_LE(res.irq_latency_ticks, quantum_ticks);
  EXPECT_GE(res.wfi_wakeups, 1u);
  EXPECT_GT(res.timer_ticks, 0u);
  EXPECT_STREQ(res.nested_log, "<.U>L");  // urgent preempted the timer; lazy waited for it
  // The GIC's line rose in the delta cycle after the write that pended it:
  // the next instruction is the handler's, not one a quantum later.
  EXPECT_EQ(res.urgent_spins, 0u);

  // A register read back from every peripheral.
  EXPECT_EQ(res.simctrl_id, 0x534C5650u);
  EXPECT_NE(res.uart_cr & 0x10u, 0u);
  EXPECT_EQ(res.gic_priority, 0xA5u);
  EXPECT_EQ(res.tracemark_open, 2u);
  EXPECT_EQ(res.timer_compare_lo, 0x12345678u);

  // Each check is a named slice on the CPU's firmware track.
  const nlohmann::json trace = nlohmann::json::parse(test::read_file(dir + "/run/trace.json"));
  int cpu_pid = -1;
  for (const auto& e : trace["traceEvents"])
    if (e["ph"] == "M" && e["name"] == "process_name" && e["args"]["name"] == "cpu")
      cpu_pid = e["pid"];
  std::set<std::string> slices;
  for (const auto& e : trace["traceEvents"]) {
    if (e["ph"] == "X" && e["cat"] == "fw" && e["pid"] == cpu_pid) slices.insert(e["name"]);
  }
  EXPECT_EQ(slices, (std::set<std::string>{"float", "neon", "timer", "timer_irq", "wfi", "nested",
                                           "mmio", "mmio-open"}));
}

TEST(CpuSelftest, AFirmwareExitCodeOtherThanZeroFailsTheRun) {
  const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_hello.yaml";
  const std::string dir = test::fresh_directory("cpu-exit-code");
  const auto r = test::run_process({SLAMVP_BINARY, "run", scenario, "--set",
                                    "software.firmware=exit_code", "--out", dir + "/run"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("slamvp: error: slamvp/cpu: the firmware exited with code 3"),
            std::string::npos)
      << r.err;
  const nlohmann::json m = nlohmann::json::parse(test::read_file(dir + "/run.failed/metrics.json"));
  EXPECT_EQ(m["status"], "failed");
  EXPECT_EQ(m["end_reason"], "firmware_exit");
  EXPECT_EQ(m["cpu"]["exit_code"], 3);
  EXPECT_EQ(test::read_file(dir + "/run.failed/console.log"), "failing on purpose\n");
}

TEST(CpuSelftest, ADumpedSymbolMustBeADataObjectOfTheFirmware) {
  const std::string scenario = std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_selftest.yaml";
  const std::string dir = test::fresh_directory("cpu-bad-symbol");
  auto r = test::run_process({SLAMVP_BINARY, "run", scenario, "--set",
                              "software.dump_symbols=[no_such_thing]", "--out", dir + "/run"});
  EXPECT_EQ(r.exit_code, 2);  // bad input, known before simulating: nothing written
  EXPECT_FALSE(std::filesystem::exists(dir + "/run.failed"));
  EXPECT_NE(r.err.find("software.dump_symbols.0: no symbol 'no_such_thing' in "), std::string::npos)
      << r.err;
  r = test::run_process({SLAMVP_BINARY, "run", scenario, "--set", "software.dump_symbols=[main]",
                         "--out", dir + "/run2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'main' in "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is not a data object with a size"), std::string::npos) << r.err;
}
