// Each device's README holds its register table as the table in its regs.h
// makes it (vp::markdown_table), between "<!-- registers: NAME -->" and
// "<!-- end registers -->". With SLAMVP_UPDATE_REGISTER_TABLES=1 the test
// writes the tables into the READMEs instead of comparing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "vp/bus/register_bank.h"
#include "vp/periph/gic/regs.h"
#include "vp/periph/simctrl/regs.h"
#include "vp/periph/timer/regs.h"
#include "vp/periph/tracemark/regs.h"
#include "vp/periph/uart/regs.h"
#include "vp/scenario/components.h"

namespace {

struct Documented {
  std::string device;
  std::string readme;  // relative to the source tree
  const vp::RegisterInfo* table;
  size_t entries;
};
void PrintTo(const Documented& d, std::ostream* os) {
  *os << d.device;
}

// The platform's own devices, then every registered component with a
// register table (its descriptor names the table and the README).
std::vector<Documented> documented() {
  static constexpr vp::RegisterInfo kUart[] = {UART_REGISTERS(SLAMVP_REGISTER)};
  static constexpr vp::RegisterInfo kSimctrl[] = {SIMCTRL_REGISTERS(SLAMVP_REGISTER)};
  static constexpr vp::RegisterInfo kTracemark[] = {TRACEMARK_REGISTERS(SLAMVP_REGISTER)};
  static constexpr vp::RegisterInfo kTimer[] = {GTIMER_REGISTERS(SLAMVP_REGISTER)};
  static constexpr vp::RegisterInfo kGic[] = {GIC_REGISTERS(SLAMVP_REGISTER)};
  std::vector<Documented> d = {
      {"uart", "vp/periph/README.md", kUart, std::size(kUart)},
      {"simctrl", "vp/periph/README.md", kSimctrl, std::size(kSimctrl)},
      {"tracemark", "vp/periph/README.md", kTracemark, std::size(kTracemark)},
      {"global_timer", "vp/periph/README.md", kTimer, std::size(kTimer)},
      {"gic", "vp/periph/README.md", kGic, std::size(kGic)},
  };
  for (const vp::ComponentSection& c : vp::component_sections())
    if (c.registers.rows)
      d.push_back({c.name, c.registers.readme, c.registers.rows, c.registers.count});
  return d;
}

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
  const std::string table = vp::markdown_table(d.table, d.entries);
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

INSTANTIATE_TEST_SUITE_P(EveryDevice, RegisterTables, ::testing::ValuesIn(documented()),
                         [](const ::testing::TestParamInfo<Documented>& i) {
                           return i.param.device;
                         });
