// The ISS's speed in the platform against unicorn alone, on the same
// firmware (compute.elf) with the same instruction counting (a block hook
// calling vp::block_instructions). The platform adds SystemC: quantum
// synchronisation, the trace-marker and UART MMIO, the bus. Goal: a ratio of
// at least 0.8. Each benchmark runs the firmware once to its exit.
#include <benchmark/benchmark.h>
#include <unicorn/unicorn.h>

#include <chrono>
#include <cstdlib>
#include <systemc>
#include <vector>

#include "vp/cpu/elf_image.h"
#include "vp/cpu/instruction_count.h"
#include "vp/kernel/report.h"
#include "vp/periph/memory_map.h"
#include "vp/periph/simctrl/regs.h"
#include "vp/scenario/scenario.h"
#include "vp/top/platform.h"

namespace {

const std::string kFirmware = std::string(SLAMVP_FIRMWARE_DIR) + "/compute.elf";
double g_standalone_mips = 0, g_platform_mips = 0;

struct Standalone {
  uc_engine* uc = nullptr;
  std::vector<uint8_t> ram = std::vector<uint8_t>(SLAMVP_FIRMWARE_SIZE);
  uint64_t instructions = 0;
  bool exited = false;
};

void on_block(uc_engine* uc, uint64_t address, uint32_t size, void* user) {
  auto* s = static_cast<Standalone*>(user);
  uint32_t cpsr = 0;
  uc_reg_read(uc, UC_ARM_REG_CPSR, &cpsr);
  s->instructions += vp::block_instructions(s->ram.data() + (address - SLAMVP_FIRMWARE_BASE), size,
                                            cpsr & (1u << 5));
  if (s->exited) uc_emu_stop(uc);
}

uint64_t on_mmio_read(uc_engine*, uint64_t, unsigned, void*) {
  return 0;
}  // UART never full
void on_mmio_write(uc_engine* uc, uint64_t offset, unsigned, uint64_t, void* user) {
  if (0xE0000000ull + offset == SLAMVP_SIMCTRL_BASE + SIMCTRL_EXIT) {
    static_cast<Standalone*>(user)->exited = true;
    uc_emu_stop(uc);
  }
}

void BM_UnicornStandalone(benchmark::State& state) {
  for (auto _ : state) {
    Standalone s;
    const vp::ElfImage image = vp::load_elf(kFirmware, SLAMVP_FIRMWARE_BASE, SLAMVP_FIRMWARE_SIZE);
    uc_open(UC_ARCH_ARM, UC_MODE_ARM, &s.uc);
    uc_ctl_set_cpu_model(s.uc, UC_CPU_ARM_CORTEX_A9);
    uc_mem_map_ptr(s.uc, SLAMVP_FIRMWARE_BASE, s.ram.size(), UC_PROT_ALL, s.ram.data());
    uc_mmio_map(s.uc, 0xE0000000ull, 0x20000000ull, on_mmio_read, &s, on_mmio_write, &s);
    for (const auto& seg : image.segments)
      std::copy(seg.bytes.begin(), seg.bytes.end(),
                s.ram.begin() + (seg.address - SLAMVP_FIRMWARE_BASE));
    uc_hook hook;
    uc_hook_add(s.uc, &hook, UC_HOOK_BLOCK, reinterpret_cast<void*>(&on_block), &s, 1, 0);
    const auto t0 = std::chrono::steady_clock::now();
    uint32_t pc = image.entry;
    while (!s.exited) {
      if (uc_emu_start(s.uc, pc, 0xFFFFFFFFull, 0, 0) != UC_ERR_OK) break;
      uc_reg_read(s.uc, UC_ARM_REG_PC, &pc);
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    g_standalone_mips = static_cast<double>(s.instructions) / wall / 1e6;
    state.counters["MIPS"] = g_standalone_mips;
    state.counters["instructions"] = static_cast<double>(s.instructions);
    uc_close(s.uc);
  }
}
BENCHMARK(BM_UnicornStandalone)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_PlatformIss(benchmark::State& state) {
  for (auto _ : state) {
    vp::Scenario scenario =
        vp::config::load_scenario(std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_compute.yaml");
    vp::StatsRegistry stats;
    vp::Tracer tracer;
    vp::FrameTable frames(tracer);
    vp::Platform platform("top", scenario, stats, tracer, frames);
    const auto t0 = std::chrono::steady_clock::now();
    sc_core::sc_start(vp::to_sc_time(scenario.run.sim_time));
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    g_platform_mips = static_cast<double>(platform.cpu->instructions()) / wall / 1e6;
    state.counters["MIPS"] = g_platform_mips;
    state.counters["instructions"] = static_cast<double>(platform.cpu->instructions());
    if (g_standalone_mips > 0)
      state.counters["ratio_to_standalone"] = g_platform_mips / g_standalone_mips;
  }
}
BENCHMARK(BM_PlatformIss)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
