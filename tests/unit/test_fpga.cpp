// FPGA resource and fmax estimates (vp/fpga, ip/*/resources.h): the
// correlator's cores against seed 001's synthesis table (ALGORITHMS.md),
// block RAM by width and depth, and the fit check against the device.
#include <gtest/gtest.h>

#include "ip/correlator/resources.h"
#include "ip/fast_brief/resources.h"
#include "ip/hoofr_match/resources.h"
#include "vp/fpga/fpga.h"
#include "vp/scenario/scenario.h"

using vp::config::load_scenario;
using vp::config::ScenarioError;

namespace {

const vp::FpgaResources& part(const vp::IpEstimate& e, const std::string& name) {
  for (const auto& [n, r] : e.parts)
    if (n == name) return r;
  throw std::runtime_error("no part " + name);
}

vp::IpEstimate correlator_with(uint64_t cores, const std::string& popcount, uint64_t width = 640) {
  vp::CorrelatorConfig c;
  c.n = cores;
  c.popcount = popcount;
  return correlator::estimate(c, width, 25.175e6);
}

std::vector<std::string> problems_of(const std::string& scenario,
                                     const std::vector<std::string>& sets) {
  try {
    load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/" + scenario, sets);
  } catch (const ScenarioError& e) {
    return e.lines();
  }
  return {};
}

}  // namespace

TEST(Fpga, TheCorrelatorsCoresAreTheSynthesisTable) {
  // 20 LUT-6 correlators: 9,864 LUTs and 6,850 FFs; one is a twentieth.
  const vp::FpgaResources twenty = part(correlator_with(20, "lut6"), "cores");
  EXPECT_EQ(vp::whole(twenty.lut), 9864u);
  EXPECT_EQ(vp::whole(twenty.ff), 6850u);
  EXPECT_EQ(twenty.bram18, 0.0);
  const vp::FpgaResources one = part(correlator_with(1, "lut6"), "cores");
  EXPECT_DOUBLE_EQ(one.lut, 493.2);
  EXPECT_DOUBLE_EQ(one.ff, 342.5);
  // LUT-6: ~20 % fewer LUTs than the adder tree; BRAM: ~50 % fewer, and 8 BRAMs a core.
  const vp::FpgaResources adder = part(correlator_with(1, "adder_tree"), "cores");
  const vp::FpgaResources bram = part(correlator_with(1, "bram"), "cores");
  EXPECT_DOUBLE_EQ(one.lut / adder.lut, 0.8);
  EXPECT_DOUBLE_EQ(bram.lut / adder.lut, 0.5);
  EXPECT_EQ(bram.bram18, 8.0);
  EXPECT_EQ(part(correlator_with(20, "bram"), "cores").bram18, 160.0);
  // fmax per variant.
  EXPECT_DOUBLE_EQ(correlator_with(1, "adder_tree").fmax_hz, 150.921e6);
  EXPECT_DOUBLE_EQ(correlator_with(1, "lut6").fmax_hz, 160.436e6);
  EXPECT_DOUBLE_EQ(correlator_with(1, "bram").fmax_hz, 140e6);
}

TEST(Fpga, LineBuffersTakeABram18PerLineUpTo2048PixelsAndTwoBeyond) {
  // The 9 x 9 window's 8 lines: one BRAM18 (2K x 9) each up to 2,048 pixels.
  EXPECT_EQ(part(correlator_with(20, "lut6", 2048), "descriptor").bram18, 8.0);
  EXPECT_EQ(part(correlator_with(20, "lut6", 2049), "descriptor").bram18, 16.0);
  vp::FastBriefConfig f;  // its 2 KiB FIFO: one BRAM18 as 512 x 36
  const vp::IpEstimate e = fast_brief::estimate(f, 1241, 25e6);
  EXPECT_EQ(part(e, "window").bram18, 8.0);
  EXPECT_EQ(part(e, "nms").bram18, 2.0);
  EXPECT_EQ(part(e, "fifo").bram18, 1.0);
  f.fifo = vp::ByteSize{2049};
  EXPECT_EQ(part(fast_brief::estimate(f, 1241, 25e6), "fifo").bram18, 2.0);
  vp::HoofrMatchConfig m;  // 64 KiB of staging: 32 BRAM18s; two correlator cores a lane
  const vp::IpEstimate h = hoofr_match::estimate(m);
  EXPECT_EQ(part(h, "staging").bram18, 32.0);
  EXPECT_DOUBLE_EQ(part(h, "lanes").lut, 4 * 2 * 493.2);
}

TEST(Fpga, FortyCoresDoNotFitAnXc7z010ButTwentyFitTheXc7z020) {
  const std::vector<std::string> problems =
      problems_of("track_hw_corr.yaml", {"ips.correlator.n=40", "platform.fpga.device=xc7z010"});
  ASSERT_EQ(problems.size(), 1u);
  // 40 x 493.2 in the cores, 512 + 150 beside them; fast_brief's own figure beside it.
  const vp::Scenario twenty =
      load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/track_hw_corr.yaml");
  const auto ips = vp::estimate_ips(twenty);
  ASSERT_EQ(ips.size(), 2u);
  const uint64_t fast_brief_luts = vp::whole(ips[0].total.lut);
  const uint64_t correlator_luts = vp::whole(40 * 493.2 + 512 + 150);
  EXPECT_EQ(problems[0],
            "--set platform.fpga.device=xc7z010: platform.fpga.device: the enabled IPs need " +
                std::to_string(fast_brief_luts + correlator_luts).insert(2, ",") +
                " LUTs (fast_brief " + std::to_string(fast_brief_luts).insert(1, ",") +
                ", correlator " + std::to_string(correlator_luts).insert(2, ",") +
                ") of the xc7z010's 17,600; platform.fpga.allow_overfit makes it a warning");
  EXPECT_TRUE(problems_of("track_hw_corr.yaml", {"platform.fpga.device=xc7z020"}).empty());
  EXPECT_TRUE(
      problems_of("track_hw_corr.yaml", {"ips.correlator.n=40", "platform.fpga.device=xc7z010",
                                         "platform.fpga.allow_overfit=true"})
          .empty());
  // Block RAM runs out first with the BRAM popcount: 64 x 8 + the line buffers.
  const auto bram =
      problems_of("track_hw_corr.yaml", {"ips.correlator.n=64", "ips.correlator.popcount=bram"});
  ASSERT_EQ(bram.size(), 1u);
  EXPECT_NE(bram[0].find("need 531 BRAM18s (fast_brief 11, correlator 520) of the xc7z020's 280"),
            std::string::npos)
      << bram[0];
}

TEST(Fpga, AClockAboveAnIpsFmaxIsRefusedAtItsKey) {
  const auto p = problems_of("hoofr_vga_hw.yaml", {"ips.hoofr_match.clock=170MHz"});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("ips.hoofr_match.clock: 170 MHz is above hoofr_match's fmax 160.436 MHz"),
            std::string::npos)
      << p[0];
  EXPECT_TRUE(problems_of("hoofr_vga_hw.yaml", {"ips.hoofr_match.clock=160MHz"}).empty());
}
