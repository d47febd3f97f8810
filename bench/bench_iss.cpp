// The ISS's speed in the platform against unicorn alone, on the same
// firmware (compute.elf, its loop length software.compute.rounds, the
// benchmark's argument: 120 M rounds are 1.08e9 guest instructions) with
// the same instruction counting (a block hook calling vp::block_instructions).
// The platform adds SystemC: quantum synchronisation, the trace-marker and
// UART MMIO, the bus. Only execution is timed, from the first instruction
// to the exit, and only the instructions run in that window are counted:
// the ELF loading, unicorn's set-up and the platform's elaboration are not.
// Goal: a ratio of at least 0.9. Each benchmark runs the firmware once to
// its exit; one platform per process (SystemC elaborates once), so repeat
// by running the binary again, not with --benchmark_repetitions.
#include <benchmark/benchmark.h>
#include <unicorn/unicorn.h>

#include <chrono>
#include <cstdlib>
#include <string>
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

constexpr int64_t kRounds = 120000000;

struct Standalone {
  uint32_t rounds = 0;
  uc_engine* uc = nullptr;
  std::vector<uint8_t> ram = std::vector<uint8_t>(SLAMVP_FIRMWARE_SIZE);
  uint64_t instructions = 0;
  vp::BlockStates states;  // as the CPU model counts: CPSR read once per new block
  bool exited = false;
};

void on_block(uc_engine* uc, uint64_t address, uint32_t size, void* user) {
  auto* s = static_cast<Standalone*>(user);
  s->instructions +=
      s->states.count(s->ram.data() + (address - SLAMVP_FIRMWARE_BASE), address, size, [uc] {
        uint32_t cpsr = 0;
        uc_reg_read(uc, UC_ARM_REG_CPSR, &cpsr);
        return (cpsr & (1u << 5)) != 0;
      });
  if (s->exited) uc_emu_stop(uc);
}

// The sim control's loop length; everything else (the UART's status) reads 0: never full.
uint64_t on_mmio_read(uc_engine*, uint64_t offset, unsigned, void* user) {
  if (0xE0000000ull + offset == SLAMVP_SIMCTRL_BASE + SIMCTRL_PARAM(SIMCTRL_PARAM_COMPUTE_ROUNDS))
    return static_cast<Standalone*>(user)->rounds;
  return 0;
}
void on_mmio_write(uc_engine* uc, uint64_t offset, unsigned, uint64_t, void* user) {
  if (0xE0000000ull + offset == SLAMVP_SIMCTRL_BASE + SIMCTRL_EXIT) {
    static_cast<Standalone*>(user)->exited = true;
    uc_emu_stop(uc);
  }
}

void BM_UnicornStandalone(benchmark::State& state) {
  for (auto _ : state) {
    Standalone s;
    s.rounds = static_cast<uint32_t>(state.range(0));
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
BENCHMARK(BM_UnicornStandalone)->Arg(kRounds)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_PlatformIss(benchmark::State& state) {
  for (auto _ : state) {
    vp::Scenario scenario = vp::config::load_scenario(
        std::string(SLAMVP_SOURCE_DIR) + "/scenarios/cpu_compute.yaml",
        {"software.compute.rounds=" + std::to_string(state.range(0)), "run.sim_time=3600 s"});
    vp::StatsRegistry stats;
    vp::Tracer tracer;
    vp::FrameTable frames(tracer);
    vp::Platform platform("top", scenario, stats, tracer, frames);
    // Elaboration and the time-0 deltas (the CPU's first quantum among them)
    // outside the window; their instructions are not counted either.
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
    const uint64_t before = platform.cpu->instructions();
    const auto t0 = std::chrono::steady_clock::now();
    sc_core::sc_start();  // to the firmware's exit
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const uint64_t run = platform.cpu->instructions() - before;
    g_platform_mips = static_cast<double>(run) / wall / 1e6;
    state.counters["MIPS"] = g_platform_mips;
    state.counters["instructions"] = static_cast<double>(run);
    if (g_standalone_mips > 0)
      state.counters["ratio_to_standalone"] = g_platform_mips / g_standalone_mips;
  }
}
BENCHMARK(BM_PlatformIss)->Arg(kRounds)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
