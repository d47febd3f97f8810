// Each device's README holds its register table as the table in its regs.h
// makes it (vp::markdown_table), between "<!-- registers: NAME -->" and
// "<!-- end registers -->". With SLAMVP_UPDATE_REGISTER_TABLES=1 the test
// writes the tables into the READMEs instead of comparing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>

#include "ip/correlator/model.h"
#include "ip/fast_brief/model.h"
#include "ip/hoofr_extract/model.h"
#include "ip/hoofr_match/model.h"
#include "tests/support/services.h"
#include "vp/periph/axi_dma/axi_dma.h"
#include "vp/periph/gic/gic.h"
#include "vp/periph/simctrl/simctrl.h"
#include "vp/periph/timer/global_timer.h"
#include "vp/periph/tracemark/tracemark.h"
#include "vp/periph/uart/uart.h"
#include "vp/periph/vdma/vdma.h"

namespace {

struct Documented {
  const char* device;
  const char* readme;  // relative to the source tree
  std::function<std::unique_ptr<vp::Device>(const vp::Services&)> make;
};

const Documented kDevices[] = {
    {"uart", "vp/periph/README.md",
     [](const vp::Services& s) { return std::make_unique<vp::Uart>("uart", s, false); }},
    {"simctrl", "vp/periph/README.md",
     [](const vp::Services& s) {
       return std::make_unique<vp::SimControl>("simctrl", s, 0,
                                               std::array<uint32_t, SIMCTRL_PARAMS>{},
                                               std::array<uint32_t, SIMCTRL_PLATFORMS>{});
     }},
    {"tracemark", "vp/periph/README.md",
     [](const vp::Services& s) {
       return std::make_unique<vp::TraceMarker>("tracemark", s, "cpu");
     }},
    {"global_timer", "vp/periph/README.md",
     [](const vp::Services& s) {
       return std::make_unique<vp::GlobalTimer>("global_timer", s, vp::Frequency{333333333});
     }},
    {"gic", "vp/periph/README.md",
     [](const vp::Services& s) { return std::make_unique<vp::GicLite>("gic", s); }},
    {"vdma", "vp/periph/vdma/README.md",
     [](const vp::Services& s) {
       return std::make_unique<vp::Vdma>("vdma", s, vp::VdmaConfig{}, 8);
     }},
    {"dma", "vp/periph/axi_dma/README.md",
     [](const vp::Services& s) {
       return std::make_unique<vp::AxiDma>("dma", s, vp::DmaConfig{}, 8);
     }},
    {"fast_brief", "ip/fast_brief/README.md",
     [](const vp::Services& s) {
       return std::make_unique<vp::FastBriefIp>("fast_brief", s, vp::FastBriefConfig{},
                                                vp::CameraConfig{});
     }},
    {"correlator", "ip/correlator/README.md",
     [](const vp::Services& s) {
       return std::make_unique<vp::CorrelatorIp>("correlator", s, vp::CorrelatorConfig{},
                                                 vp::CameraConfig{});
     }},
    {"hoofr_extract", "ip/hoofr_extract/README.md",
     [](const vp::Services& s) {
       return std::make_unique<vp::HoofrExtractIp>("hoofr_extract", s, vp::HoofrExtractConfig{},
                                                   vp::CameraConfig{});
     }},
    {"hoofr_match", "ip/hoofr_match/README.md",
     [](const vp::Services& s) {
       return std::make_unique<vp::HoofrMatchIp>("hoofr_match", s, vp::HoofrMatchConfig{}, 8);
     }},
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class RegisterTables : public ::testing::TestWithParam<Documented> {};

}  // namespace

TEST_P(RegisterTables, TheReadmeShowsTheTableOfRegsH) {
  const Documented& d = GetParam();
  test::ServiceSet shared;
  const std::unique_ptr<vp::Device> device = d.make(shared.services);
  const vp::RegisterBank& bank = device->registers();
  const std::string table = vp::markdown_table(bank.table(), bank.entries());
  const std::string path = std::string(SLAMVP_SOURCE_DIR) + "/" + d.readme;
  std::string text = read_text(path);
  const std::string begin = std::string("<!-- registers: ") + d.device + " -->\n";
  const std::string end = "<!-- end registers -->";
  const size_t at = text.find(begin);
  ASSERT_NE(at, std::string::npos) << path << " has no " << begin;
  const size_t from = at + begin.size(), to = text.find(end, from);
  ASSERT_NE(to, std::string::npos) << path << ": no " << end << " after " << begin;
  if (std::getenv("SLAMVP_UPDATE_REGISTER_TABLES")) {
    text.replace(from, to - from, table);
    std::ofstream(path) << text;
    return;
  }
  EXPECT_EQ(text.substr(from, to - from), table)
      << path << ": the " << d.device
      << " register table differs from regs.h; SLAMVP_UPDATE_REGISTER_TABLES=1 ctest -R "
         "RegisterTables rewrites it";
}

INSTANTIATE_TEST_SUITE_P(EveryDevice, RegisterTables, ::testing::ValuesIn(kDevices),
                         [](const ::testing::TestParamInfo<Documented>& i) {
                           return std::string(i.param.device);
                         });
