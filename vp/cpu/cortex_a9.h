// The ARM Cortex-A9: unicorn-engine (ARMv7-A, VFP/NEON) as the instruction-set
// simulator, inside an SC_THREAD with a tlm_quantumkeeper.
//
// Timing: instructions x CPI cycles at the CPU clock. Instructions are counted
// per translated block (ARM: 4 bytes each; Thumb: decoded 16/32-bit), and the
// block hook ends a quantum of `quantum_instructions` by stopping unicorn,
// after which the thread synchronises with SystemC time.
// Memory: the DDR is mapped into unicorn directly from the DMI pointer the bus
// grants; the device windows (PL and peripherals) are MMIO whose accesses become b_transport on
// the CPU's socket, with the quantum's local time. With memory_model: cache,
// every fetch and data access is looked up in a tag-only cache model, and its
// misses become line fills (and write-backs) on the CPU's socket, through the
// interconnect to the DDR, where they contend with the other masters.
// Interrupts: a block hook that sees the IRQ line high with CPSR.I clear
// stops the ISS; the exception entry is then emulated (IRQ mode, SPSR, LR =
// next PC + 4, PC = VBAR + 0x18). WFI returns from unicorn with PC after it:
// the thread waits for the IRQ line without running the ISS (idle time).
// Faults (unmapped access, bus error response, undefined instruction) end the
// run with one line naming the fault, PC, address and instruction word.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/tlm_quantumkeeper.h>
#include <unicorn/unicorn.h>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "cache_model.h"
#include "elf_image.h"
#include "vp/bus/master_stats.h"
#include "vp/bus/transaction_timing.h"
#include "vp/cpu/cpu_config.h"
#include "vp/cpu/instruction_count.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/periph/platform_map.h"

namespace vp {

class CortexA9 : public sc_core::sc_module {
 public:
  tlm_utils::simple_initiator_socket<CortexA9> socket;
  sc_core::sc_in<bool> irq;  // level, from the interrupt controller

  CortexA9(sc_core::sc_module_name name, const CpuConfig& config, ElfImage image,
           StatsRegistry& stats, Tracer& tracer);
  ~CortexA9() override;

  // Called by sim control when the firmware exits: the CPU stops at once.
  void halt(int exit_code);
  bool halted() const { return halted_; }
  int exit_code() const { return exit_code_; }
  uint64_t instructions() const { return instructions_; }
  uint32_t pc() const;

  // --- Debugger control: what a gdb remote stub needs, all of it here. ---
  // Start: before the first instruction (stop_at_start); Breakpoint and Step
  // before the instruction at pc; Interrupt: a request_stop (a debugger's
  // Ctrl-C, a bus watchpoint) taken at the next instruction boundary or in
  // WFI; Watch: after an instruction whose access watch_filter accepted.
  enum class DebugStop { Start, Breakpoint, Step, Interrupt, Watch };
  // Called in the CPU's thread when execution stops for the debugger, with
  // the PC of the next instruction (bit 0 set in Thumb state). It may read
  // and write registers and memory, change breakpoints and watching, request
  // a step, and block the host thread for as long as it likes: nothing else
  // in the simulation runs meanwhile. Stops do not synchronise with SystemC
  // (the ISS stays ahead of it by its local time, debug_time() is the CPU's
  // time) and do not move the quantum's ends: a debugged run executes and
  // times exactly what an undebugged one does.
  std::function<void(DebugStop, uint32_t pc)> on_debug_stop;
  void stop_at_start() { stop_at_start_ = true; }
  void add_breakpoint(uint32_t address);
  void remove_breakpoint(uint32_t address);
  void request_step();  // after resuming, stop again after one instruction
  // Stop at the next instruction boundary (or now, in WFI) with `reason`.
  // request_stop: from a SystemC process; request_stop_from_host: from any host thread.
  void request_stop(DebugStop reason);
  void request_stop_from_host();  // DebugStop::Interrupt
  // The CPU's own loads and stores to RAM (not its instruction fetches) go
  // through `watch_filter` while watching is on; true stops after the instruction.
  std::function<bool(uint64_t address, unsigned size, bool write)> watch_filter;
  void set_watching(bool on);
  // r0-r15 as 0-15, CPSR as 16 (gdb's ARM register order).
  uint32_t read_register(unsigned index) const;
  void write_register(unsigned index, uint32_t value);
  uint64_t read_vfp(unsigned d) const;  // d0-d31
  void write_vfp(unsigned d, uint64_t value);
  uint32_t read_fpscr() const;
  void write_fpscr(uint32_t value);
  bool read_memory(uint32_t address, void* out, uint32_t size) const;  // the ISS's RAM view
  // A debug access (transport_dbg) through the CPU's socket: the CPU's
  // address map, DDR and every device register, without side effects.
  // Returns the bytes moved. A write over the firmware's code retranslates it.
  unsigned debug_access(bool write, uint64_t address, uint8_t* data, unsigned length);
  // The CPU's simulated time: SystemC's plus the ISS's lead in this quantum.
  sc_core::sc_time debug_time() const { return sc_core::sc_time_stamp() + local_time(); }
  bool sleeping() const { return sleeping_; }  // in WFI, waiting for an interrupt

 private:
  void run();
  void map_memory();
  void fault(const std::string& what, uint64_t address);
  void locate_fault(uint32_t block_start);
  void enter_irq(uint32_t next_pc);
  sc_core::sc_time local_time() const;  // the ISS's time ahead of SystemC in this quantum
  void sync();                          // catch SystemC up with the ISS
  // b_transport at the ISS's local time; the returned delay becomes the new local time.
  void transport(tlm::tlm_generic_payload& gp);
  void cache_access(uint64_t address, unsigned size, bool write);
  bool line_transfer(bool write, uint64_t line);
  bool stopped_at_wfi(uint32_t pc);
  uint32_t instruction_word(uint32_t pc);
  uint64_t mmio(bool write, uint64_t address, unsigned size, uint64_t value);

  static void on_block(uc_engine* uc, uint64_t address, uint32_t size, void* self);
  // on_block()'s rare cases (an IRQ line up, a debugger's resume or stop, the
  // end of a quantum, a halt), out of line: the per-block path saves fewer
  // registers.
  void on_block_checks(uc_engine* uc, uint64_t address, uint32_t size);
  void count_block(uc_engine* uc, uint64_t address, uint32_t size);
  static bool on_unmapped(uc_engine* uc, uc_mem_type type, uint64_t address, int size,
                          int64_t value, void* self);
  static uint64_t on_mmio_read(uc_engine* uc, uint64_t offset, unsigned size, void* self);
  static void on_mmio_write(uc_engine* uc, uint64_t offset, unsigned size, uint64_t value,
                            void* self);
  static void on_memory(uc_engine* uc, uc_mem_type type, uint64_t address, int size, int64_t value,
                        void* self);
  static void on_code(uc_engine* uc, uint64_t address, uint32_t size, void* self);
  static void on_watch(uc_engine* uc, uc_mem_type type, uint64_t address, int size, int64_t value,
                       void* self);
  void update_debug_hook();  // the per-instruction hook runs only while a debugger needs it
  void debug_stop(DebugStop reason, uint32_t pc);
  // Hands a stop to on_debug_stop and takes back the PC it resumes at.
  // `in_checked_block`: the stop is inside (or at the start of) a block the
  // block hook has already checked for IRQs and the quantum's end.
  void serve_debug_stop(DebugStop reason, uint32_t& pc, bool in_checked_block);
  uint32_t current_pc() const;  // PC with bit 0 from CPSR.T
  void retranslate(uint64_t begin, uint64_t end);

  CpuConfig config_;
  ElfImage image_;
  ClockDomain clock_;
  uc_engine* uc_ = nullptr;
  tlm_utils::tlm_quantumkeeper quantum_;
  uint8_t* ram_ = nullptr;
  uint64_t ram_base_ = 0, ram_size_ = 0;

  uint64_t instructions_ = 0;
  // One running count per block; the quantum's and the span's counts are
  // differences from where they began (modulo 2^64, as counters would be).
  uint64_t quantum_start_ = 0;  // instructions_ at the last synchronisation with SystemC
  uint64_t span_start_ = 0;     // instructions_ when the local time's span began
  uint64_t quantum_instructions() const { return instructions_ - quantum_start_; }
  uint64_t span_instructions() const { return instructions_ - span_start_; }
  // on_block() takes its checks once quantum_instructions() reaches this: the
  // quantum's length, or 0 while the IRQ line is up, a halt is pending or a
  // debugger's resume is to be recognised (refresh_block_checks() keeps it),
  // so the per-block path compares once instead of four times.
  uint64_t block_checks_at_ = 0;
  void refresh_block_checks();
  void read_irq_line();  // irq_level_ from the line, and the checks' limit with it
  // Local time = base_time_ + the cycles of span_instructions(); a transport
  // resets the base to the delay it returns (the access's latency included).
  sc_core::sc_time base_time_;
  bool halted_ = false;
  bool hook_stopped_ = false;  // the block hook ended this uc_emu_start (quantum, IRQ, halt)
  bool irq_entry_ = false;     // the block hook saw a deliverable IRQ and stopped the ISS
  sc_core::sc_time idle_;      // time spent in WFI
  uint32_t next_pc_after_entry_ = 0;
  struct MmioWindow {
    CortexA9* cpu;
    uint64_t base;
  };
  std::array<MmioWindow, std::size(kBusWindows)> mmio_windows_{};
  std::unique_ptr<CacheModel> cache_;  // memory_model: cache
  std::vector<uint8_t> line_buffer_;
  std::unique_ptr<MasterStats> bus_stats_;  // bus.masters.cpu: the cache's line transfers
  TransactionTiming line_timing_;
  bool replaying_ = false;  // re-running a faulting block: no cache traffic, no time
  int exit_code_ = 0;
  bool faulted_ = false;
  std::string fault_;
  uint64_t fault_address_ = 0;
  static constexpr uint32_t kNoPc = 0xFFFFFFFFu;
  uint32_t fault_pc_ = kNoPc;  // PC of the faulting access, when a hook knows it

  // Debugger state.
  std::set<uint32_t> breakpoints_;
  bool stepping_ = false, step_started_ = false;
  uc_hook code_hook_ = 0;
  bool code_hook_on_ = false;
  uc_hook watch_hook_ = 0;
  bool watching_ = false, watch_hook_on_ = false;
  bool watch_stop_pending_ = false;  // an access matched: stop before the next instruction
  bool stop_at_start_ = false;
  bool sleeping_ = false;
  // A requested stop (a DebugStop's value), or -1; written from any thread.
  std::atomic<int> requested_stop_{-1};
  // Wakes the CPU from WFI for a requested stop; the host thread's way in.
  struct StopWake : sc_core::sc_prim_channel {
    sc_core::sc_event event;
    StopWake() : sc_core::sc_prim_channel("debug_wake") {}
    void update() override { event.notify(sc_core::SC_ZERO_TIME); }
  };
  std::unique_ptr<StopWake> stop_wake_;
  // The PC a debugger resumed at: the block translated from there is the
  // rest of a block already checked for IRQs and the quantum's end, so it
  // is not checked again (a stop must not add a synchronisation point).
  uint32_t resume_pc_ = kNoPc;
  uint32_t it_start_ = 0, it_end_ = 0;  // the last Thumb IT block seen: [IT, end)
  uint32_t stopped_before_ = kNoPc;     // the block the block hook stopped before
  bool started_ = false;                // the ISS has run (there are translated blocks)
  bool debug_stopped_ = false;
  DebugStop debug_reason_ = DebugStop::Breakpoint;
  uint32_t skip_breakpoint_at_ = kNoPc;          // resuming from a breakpoint does not hit it again
  uint32_t block_address_ = 0, block_size_ = 0;  // the block being run (counted)
  bool block_thumb_ = false;
  BlockStates block_states_;  // each block's ARM/Thumb state, read from CPSR once
  bool irq_level_ = false;    // irq as SystemC left it when the ISS last yielded
                              // (set by read_irq_line() only)

  Tracer& tracer_;
  TraceTrack track_;
  TraceTrack bus_track_;  // line fills and write-backs
};

}  // namespace vp
