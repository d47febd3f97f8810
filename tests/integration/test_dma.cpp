// The AXI DMA driven by firmware through the ISS (scenarios/dma_loopback.yaml),
// in scatter-gather and in simple mode: the firmware's own checks of the
// register semantics, read back from memory, and the bus traffic they imply.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "sw/apps/dma_test/results.h"
#include "tests/support/process.h"

namespace {
void check_mode(bool scatter_gather) {
  const std::string dir = test::fresh_directory(scatter_gather ? "dma-sg" : "dma-simple");
  const auto r = test::run_process(
      {SLAMVP_BINARY, "run", std::string(SLAMVP_SOURCE_DIR) + "/scenarios/dma_loopback.yaml",
       "--out", dir + "/run", "-q", "--set",
       std::string("platform.dma.scatter_gather=") + (scatter_gather ? "true" : "false")});
  ASSERT_EQ(r.exit_code, 0) << r.err << test::read_file(dir + "/run.failed/console.log");
  dma_test_results res;
  const std::string bytes = test::read_file(dir + "/run/symbols/dma_test_results.bin");
  ASSERT_EQ(bytes.size(), sizeof res);
  std::memcpy(&res, bytes.data(), sizeof res);
  EXPECT_EQ(res.scatter_gather, scatter_gather ? 1u : 0u);
  EXPECT_EQ(res.halted_after_reset, 1u);
  EXPECT_EQ(res.idle_when_running, 1u);
  EXPECT_EQ(res.busy_while_moving, 1u);
  EXPECT_EQ(res.ioc_interrupts, 2u);  // one per channel
  EXPECT_EQ(res.data_matches, 1u);
  EXPECT_EQ(res.s2mm_bytes, DMA_TEST_BYTES);
  EXPECT_EQ(res.descriptors_complete, scatter_gather ? 2 * DMA_TEST_DESCRIPTORS : 0u);
  EXPECT_EQ(res.eof_on_last, 1u);
  EXPECT_EQ(res.ioc_cleared, 1u);
  EXPECT_EQ(res.decode_error, 1u);
  EXPECT_EQ(res.error_interrupts, 1u);
  EXPECT_EQ(res.internal_error, 1u);
  EXPECT_EQ(res.reset_clears, 1u);
  EXPECT_EQ(res.delay_interrupts, scatter_gather ? 2u : 0u);
  EXPECT_EQ(res.passed, 1u);
  const auto m = nlohmann::json::parse(test::read_file(dir + "/run/metrics.json"));
  const unsigned moved = DMA_TEST_BYTES + (scatter_gather ? DMA_TEST_BYTES / 2 : 0);
  EXPECT_EQ(m["dma"]["mm2s"]["bytes"], moved);
  EXPECT_EQ(m["dma"]["s2mm"]["bytes"], moved);
  const auto& port = m["bus"]["masters"]["dma"];
  // Data: 4 KiB read and 4 KiB written in 128-byte bursts (16 beats of 8 bytes).
  // Descriptors: a 32-byte fetch and a 4-byte status write each; the bad
  // source: 256 bytes, two bursts that fail (DECERR); its descriptor and the
  // zero-length one: fetched, status written.
  // The delay test: two more descriptors per channel, 1 KiB each (8 bursts).
  const unsigned descriptors = scatter_gather ? 2 * DMA_TEST_DESCRIPTORS + 4 : 0;
  const unsigned delay_test_bursts = scatter_gather ? 16 : 0;
  EXPECT_EQ(port["errors"], 2);
  EXPECT_EQ(port["reads"], 32u + delay_test_bursts + descriptors + (scatter_gather ? 2u : 0u));
  EXPECT_EQ(port["writes"], 32u + delay_test_bursts + descriptors + (scatter_gather ? 2u : 0u));
}
}  // namespace

TEST(Dma, ScatterGatherFromFirmware) {
  check_mode(true);
}

TEST(Dma, SimpleModeFromFirmware) {
  check_mode(false);
}
