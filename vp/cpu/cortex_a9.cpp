#include "cortex_a9.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "instruction_count.h"
#include "vp/bus/error_reason.h"
#include "vp/config/units.h"
#include "vp/kernel/report.h"
#include "vp/periph/platform_map.h"

namespace vp {

namespace {
const char* kMsgCpu = "slamvp/cpu";

void check(uc_err err, const char* what) {
  if (err != UC_ERR_OK) report_error(kMsgCpu, std::string(what) + ": " + uc_strerror(err));
}
}  // namespace

CortexA9::CortexA9(sc_core::sc_module_name name, const CpuConfig& config, ElfImage image,
                   StatsRegistry& stats, Tracer& tracer)
    : sc_module(name),
      socket("socket"),
      irq("irq"),
      config_(config),
      image_(std::move(image)),
      clock_(std::string(this->name()) + ".clock", config.clock),
      tracer_(tracer),
      track_(tracer.track(basename(), "firmware")),
      bus_track_(tracer.track(basename(), "bus")) {
  check(uc_open(UC_ARCH_ARM, UC_MODE_ARM, &uc_), "uc_open");
  check(uc_ctl_set_cpu_model(uc_, UC_CPU_ARM_CORTEX_A9), "select the Cortex-A9 model");
  const double cpi = config.cpi;
  stats.value("cpu.instructions", [this] { return instructions_; });
  stats.value("cpu.cycles", [this, cpi] {
    return static_cast<uint64_t>(static_cast<double>(instructions_) * cpi + 0.5);
  });
  stats.value("cpu.idle_fraction", [this] {
    const double now = sc_core::sc_time_stamp().to_seconds();
    return now > 0 ? idle_.to_seconds() / now : 0.0;
  });
  stats.value("cpu.exit_code", [this]() -> nlohmann::json {
    if (!halted_) return nullptr;
    return exit_code_;
  });
  if (config.memory_model == "cache") {
    cache_ = std::make_unique<CacheModel>(config.cache.size.bytes,
                                          static_cast<unsigned>(config.cache.ways),
                                          static_cast<unsigned>(config.cache.line.bytes));
    line_buffer_.resize(config.cache.line.bytes);
    bus_stats_ = std::make_unique<MasterStats>(stats, basename());
    stats.value("cpu.cache.hits", [this] { return cache_->hits(); });
    stats.value("cpu.cache.misses", [this] { return cache_->misses(); });
    stats.value("cpu.cache.writebacks", [this] { return cache_->writebacks(); });
  }
  stop_wake_ = std::make_unique<StopWake>();
  SC_HAS_PROCESS(CortexA9);
  SC_THREAD(run);
}

CortexA9::~CortexA9() {
  if (uc_) uc_close(uc_);
}

void CortexA9::halt(int exit_code) {
  halted_ = true;
  exit_code_ = exit_code;
  refresh_block_checks();
}

void CortexA9::refresh_block_checks() {
  block_checks_at_ =
      irq_level_ || halted_ || resume_pc_ != kNoPc ? 0 : config_.quantum_instructions;
}

void CortexA9::read_irq_line() {
  irq_level_ = irq.read();
  refresh_block_checks();
}

void CortexA9::map_memory() {
  // RAM through DMI: the DDR's storage, at its global address.
  tlm::tlm_generic_payload gp;
  gp.set_address(image_.segments.front().address);
  gp.set_command(tlm::TLM_READ_COMMAND);
  tlm::tlm_dmi dmi;
  if (!socket->get_direct_mem_ptr(gp, dmi) || !dmi.is_read_write_allowed()) {
    report_error(kMsgCpu, std::string(name()) +
                              ": the bus grants no DMI to the firmware's RAM at " +
                              format_hex(gp.get_address()));
  }
  ram_ = dmi.get_dmi_ptr();
  ram_base_ = dmi.get_start_address();
  ram_size_ = dmi.get_end_address() - dmi.get_start_address() + 1;
  check(uc_mem_map_ptr(uc_, ram_base_, ram_size_, UC_PROT_ALL, ram_), "map RAM");
  // The memory map's bus windows: accesses there are b_transport on the socket.
  for (size_t i = 0; i < mmio_windows_.size(); ++i) {
    const BusWindow& w = kBusWindows[i];
    mmio_windows_[i] = MmioWindow{this, w.base};
    check(uc_mmio_map(uc_, w.base, w.size, &CortexA9::on_mmio_read, &mmio_windows_[i],
                      &CortexA9::on_mmio_write, &mmio_windows_[i]),
          "map a device window");
  }
  for (const ElfSegment& s : image_.segments) {
    if (s.address < ram_base_ || s.address + s.memory_size > ram_base_ + ram_size_) {
      report_error(kMsgCpu,
                   "firmware segment at " + format_hex(s.address) + " is outside the DMI region");
    }
    std::copy(s.bytes.begin(), s.bytes.end(), ram_ + (s.address - ram_base_));
    // The rest of memory_size is .bss and the heap: the storage starts zeroed.
  }
  uc_hook block, unmapped;
  check(uc_hook_add(uc_, &block, UC_HOOK_BLOCK, reinterpret_cast<void*>(&CortexA9::on_block), this,
                    1, 0),
        "add the block hook");
  check(uc_hook_add(uc_, &unmapped, UC_HOOK_MEM_UNMAPPED,
                    reinterpret_cast<void*>(&CortexA9::on_unmapped), this, 1, 0),
        "add the unmapped-access hook");
  if (cache_) {
    uc_hook memory;
    check(uc_hook_add(uc_, &memory, UC_HOOK_MEM_READ | UC_HOOK_MEM_WRITE,
                      reinterpret_cast<void*>(&CortexA9::on_memory), this, ram_base_,
                      ram_base_ + ram_size_ - 1),
          "add the cache model's memory hook");
  }
}

uint32_t CortexA9::pc() const {
  uint32_t value = 0;
  uc_reg_read(uc_, UC_ARM_REG_PC, &value);
  return value;
}

uint32_t CortexA9::instruction_word(uint32_t pc) {
  uint32_t word = 0;
  uc_mem_read(uc_, pc, &word, sizeof word);
  return word;
}

void CortexA9::fault(const std::string& what, uint64_t address) {
  uint32_t pc = fault_pc_;
  if (pc == kNoPc) uc_reg_read(uc_, UC_ARM_REG_PC, &pc);
  pc &= ~1u;
  std::ostringstream msg;
  msg << name() << ": " << what << " at PC " << format_hex(pc) << ", address "
      << format_hex(address) << ", instruction " << format_hex(instruction_word(pc)) << " "
      << time_text(sc_core::sc_time_stamp() + local_time());
  report_error(kMsgCpu, msg.str());
}

void CortexA9::on_block(uc_engine* uc, uint64_t address, uint32_t size, void* user) {
  auto* self = static_cast<CortexA9*>(user);
  if (__builtin_expect(self->quantum_instructions() >= self->block_checks_at_ ||
                           self->requested_stop_.load(std::memory_order_relaxed) >= 0,
                       0)) {
    self->on_block_checks(uc, address, size);
    return;
  }
  self->count_block(uc, address, size);
}

__attribute__((noinline)) void CortexA9::on_block_checks(uc_engine* uc, uint64_t address,
                                                         uint32_t size) {
  // Stopping here keeps this block from running (it runs on resume, and is
  // counted then): decide before counting it. The IRQ line only moves while
  // SystemC runs (irq_level_ is refreshed each time the ISS yields), and
  // CPSR is read only when it is high. The rest of a block a debugger
  // stopped in was checked when the block began.
  bool resumed = false;
  if (resume_pc_ != kNoPc) {  // only after a debugger's stop: no store per block
    resumed = address == resume_pc_;
    resume_pc_ = kNoPc;
    refresh_block_checks();
  }

  if (irq_level_ && !resumed) {
    uint32_t cpsr = 0;
    uc_reg_read(uc, UC_ARM_REG_CPSR, &cpsr);
    if (!(cpsr & (1u << 7))) {  // an IRQ is deliverable and not masked
      irq_entry_ = true;
      hook_stopped_ = true;
      stopped_before_ = static_cast<uint32_t>(address);
      uc_emu_stop(uc);
      return;
    }
  }
  if (halted_ || (!resumed && quantum_instructions() >= config_.quantum_instructions)) {
    hook_stopped_ = true;
    stopped_before_ = static_cast<uint32_t>(address);
    uc_emu_stop(uc);
    return;
  }
  // A debugger's stop request: after the checks above, so resuming here repeats none of them.
  if (requested_stop_.load(std::memory_order_relaxed) >= 0) {
    const int reason = requested_stop_.exchange(-1);
    debug_reason_ = reason >= 0 ? static_cast<DebugStop>(reason) : DebugStop::Interrupt;
    debug_stopped_ = true;
    hook_stopped_ = true;
    stopped_before_ = static_cast<uint32_t>(address);
    uc_emu_stop(uc);
    return;
  }
  count_block(uc, address, size);
}

void CortexA9::count_block(uc_engine* uc, uint64_t address, uint32_t size) {
  bool thumb = false;
  const uint64_t count = block_states_.count(
      ram_ + (address - ram_base_), address, size,
      [uc] {
        uint32_t cpsr = 0;
        uc_reg_read(uc, UC_ARM_REG_CPSR, &cpsr);
        return (cpsr & (1u << 5)) != 0;
      },
      &thumb);
  // Time is derived from the count when it is needed (MMIO, sync), not per block.
  instructions_ += count;
  block_address_ = static_cast<uint32_t>(address);
  block_size_ = size;
  block_thumb_ = thumb;
  // The block's instructions are fetched through the cache: one lookup per line.
  if (cache_ && !replaying_) cache_access(address, size, false);
}

void CortexA9::on_memory(uc_engine*, uc_mem_type type, uint64_t address, int size, int64_t,
                         void* user) {
  auto* self = static_cast<CortexA9*>(user);
  if (!self->replaying_)
    self->cache_access(address, static_cast<unsigned>(size), type == UC_MEM_WRITE);
}

void CortexA9::cache_access(uint64_t address, unsigned size, bool write) {
  const uint64_t last = cache_->line_address(address + (size ? size - 1 : 0));
  for (uint64_t line = cache_->line_address(address); line <= last; line += cache_->line_bytes()) {
    const CacheModel::Outcome o = cache_->access(line, write);
    if (o.hit) continue;
    // No write buffer: the CPU waits for the write-back, then for the fill.
    if (o.writeback && !line_transfer(true, o.writeback_line)) return;
    if (!line_transfer(false, o.fill_line)) return;
  }
}

bool CortexA9::line_transfer(bool write, uint64_t line) {
  tlm::tlm_generic_payload gp;
  const unsigned bytes = cache_->line_bytes();
  // The data lives in the DDR's storage (the cache keeps tags only): a
  // write-back carries the line as it is now, a fill's data is not needed.
  if (write) std::copy_n(ram_ + (line - ram_base_), bytes, line_buffer_.data());
  gp.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  gp.set_address(line);
  gp.set_data_ptr(line_buffer_.data());
  gp.set_data_length(bytes);
  gp.set_streaming_width(bytes);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  line_timing_.wait = sc_core::SC_ZERO_TIME;
  gp.set_extension(&line_timing_);
  const sc_core::sc_time issued = sc_core::sc_time_stamp() + local_time();
  transport(gp);
  gp.clear_extension(&line_timing_);
  const sc_core::sc_time done = sc_core::sc_time_stamp() + local_time();
  if (!gp.is_response_error()) {
    bus_stats_->record(!write, bytes, done - issued, line_timing_.wait);
    if (tracer_.on(TraceCategory::Bus)) {
      tracer_.complete(TraceCategory::Bus, bus_track_, write ? "write-back" : "fill", issued, done,
                       {{"addr", format_hex(line)},
                        {"wait_ns", static_cast<double>(to_ps(line_timing_.wait)) * 1e-3}});
    }
    return true;
  }
  bus_stats_->error();
  faulted_ = true;
  fault_ = std::string("bus error (") + gp.get_response_string() + ") on a cache line " +
           (write ? "write-back" : "fill");
  fault_address_ = line;
  uc_emu_stop(uc_);
  return false;
}

sc_core::sc_time CortexA9::local_time() const {
  const auto cycles =
      static_cast<uint64_t>(static_cast<double>(span_instructions()) * config_.cpi + 0.5);
  return base_time_ + clock_.cycles(cycles);
}

void CortexA9::sync() {
  quantum_.set(local_time());
  quantum_.sync();
  quantum_start_ = span_start_ = instructions_;
  base_time_ = sc_core::SC_ZERO_TIME;
}

void CortexA9::transport(tlm::tlm_generic_payload& gp) {
  const sc_core::sc_time stamp = sc_core::sc_time_stamp();
  sc_core::sc_time delay = local_time();

  socket->b_transport(gp, delay);
  read_irq_line();  // a target that waited let SystemC run
  base_time_ = delay;
  span_start_ = instructions_;
  // A target that waited has brought SystemC time up to the ISS: a new quantum starts.
  if (sc_core::sc_time_stamp() != stamp) quantum_start_ = instructions_;
}

bool CortexA9::on_unmapped(uc_engine*, uc_mem_type type, uint64_t address, int, int64_t,
                           void* user) {
  auto* self = static_cast<CortexA9*>(user);
  self->faulted_ = true;
  self->fault_address_ = address;
  self->fault_ = type == UC_MEM_FETCH_UNMAPPED   ? "fetch from unmapped memory"
                 : type == UC_MEM_WRITE_UNMAPPED ? "write to unmapped memory"
                                                 : "read from unmapped memory";
  return false;
}

uint64_t CortexA9::mmio(bool write, uint64_t address, unsigned size, uint64_t value) {
  if (replaying_) return 0;  // the block's accesses already happened once
  tlm::tlm_generic_payload gp;
  uint8_t data[8] = {};
  for (unsigned i = 0; i < size; ++i) data[i] = static_cast<uint8_t>(value >> (8 * i));
  gp.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  gp.set_address(address);
  gp.set_data_ptr(data);
  gp.set_data_length(size);
  gp.set_streaming_width(size);
  gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
  // Room for a target's reason for an error; ours, so we remove it (the payload has no MM).
  ErrorReason reason;
  gp.set_extension(&reason);
  transport(gp);
  gp.clear_extension(&reason);
  // Let what the access changed (the GIC's IRQ line after an acknowledge or an
  // end of interrupt) settle before the next instruction looks at it.
  wait(sc_core::SC_ZERO_TIME);
  read_irq_line();
  if (gp.is_response_error()) {
    faulted_ = true;
    fault_ = std::string("bus error (") + gp.get_response_string() + ") on " +
             (write ? "write" : "read");
    if (!reason.text.empty()) fault_ += " (" + reason.text + ")";
    fault_address_ = address;
    uc_emu_stop(uc_);
    return 0;
  }
  uint64_t result = 0;
  for (unsigned i = 0; i < size; ++i) result |= static_cast<uint64_t>(data[i]) << (8 * i);
  return result;
}

uint64_t CortexA9::on_mmio_read(uc_engine*, uint64_t offset, unsigned size, void* user) {
  const auto* window = static_cast<MmioWindow*>(user);
  return window->cpu->mmio(false, window->base + offset, size, 0);
}

void CortexA9::on_mmio_write(uc_engine*, uint64_t offset, unsigned size, uint64_t value,
                             void* user) {
  const auto* window = static_cast<MmioWindow*>(user);
  CortexA9* self = window->cpu;
  self->mmio(true, window->base + offset, size, value);
  if (self->halted_) uc_emu_stop(self->uc_);  // the write ended the run (sim control)
}

void CortexA9::locate_fault(uint32_t block_start) {
  // Unicorn restores the registers to the faulting block's start and reports
  // that PC. Re-running the block with a per-instruction hook (slow, but the
  // run is ending) repeats the fault and names the exact instruction.
  uint32_t last = block_start & ~1u;
  uc_hook code;
  auto on_code = [](uc_engine*, uint64_t address, uint32_t, void* user) {
    *static_cast<uint32_t*>(user) = static_cast<uint32_t>(address);
  };
  using CodeHook = void (*)(uc_engine*, uint64_t, uint32_t, void*);
  if (uc_hook_add(uc_, &code, UC_HOOK_CODE, reinterpret_cast<void*>(static_cast<CodeHook>(on_code)),
                  &last, 1, 0) != UC_ERR_OK) {
    return;
  }
  // Translated blocks do not carry hooks added later: drop the cached ones.
  uc_ctl_remove_cache(uc_, block_start & ~0xFFFull, (block_start & ~0xFFFull) + 0x2000);
  faulted_ = false;
  const uint64_t saved_total = instructions_, saved_quantum_start = quantum_start_,
                 saved_span_start = span_start_;
  quantum_start_ = instructions_;  // no quantum stop during the re-run
  replaying_ = true;
  uc_emu_start(uc_, block_start, 0xFFFFFFFFull, 0, 0);
  replaying_ = false;
  uc_hook_del(uc_, code);
  quantum_start_ = saved_quantum_start;  // the re-run is not the firmware's time
  instructions_ = saved_total;
  span_start_ = saved_span_start;
  fault_pc_ = last;
  faulted_ = true;
}

bool CortexA9::stopped_at_wfi(uint32_t pc) {
  if (pc & 1u) {  // Thumb: WFI is 0xBF30, or 0xF3AF 0x8003 in its 32-bit form
    uint16_t h[2] = {0, 0};
    uc_mem_read(uc_, (pc & ~1u) - 2, &h[1], 2);
    if (h[1] == 0xBF30) return true;
    uc_mem_read(uc_, (pc & ~1u) - 4, h, 4);
    return h[0] == 0xF3AF && h[1] == 0x8003;
  }
  return instruction_word(pc - 4) == 0xE320F003u;  // ARM WFI
}

void CortexA9::enter_irq(uint32_t next_pc) {
  uint32_t old_cpsr = 0;
  uc_reg_read(uc_, UC_ARM_REG_CPSR, &old_cpsr);
  // IRQ mode (0x12), IRQs and aborts masked, ARM state, IT bits cleared.
  const uint32_t it_bits = (3u << 25) | (0x3Fu << 10);
  const uint32_t cpsr = (old_cpsr & ~(0x1Fu | (1u << 5) | it_bits)) | 0x12u | (1u << 7) | (1u << 8);
  uc_reg_write(uc_, UC_ARM_REG_CPSR, &cpsr);
  uc_reg_write(uc_, UC_ARM_REG_SPSR, &old_cpsr);  // the IRQ bank's SPSR, now current
  const uint32_t lr = (next_pc & ~1u) + 4;        // the handler returns with SUBS PC, LR, #4
  uc_reg_write(uc_, UC_ARM_REG_LR, &lr);
  // VBAR (CP15 c12, c0, 0). Measured on unicorn 2.0.1: the value the firmware
  // writes with MCR reads back through the sec = 0 view (sec = 1 reads 0).
  uc_arm_cp_reg vbar{15, 0, 0, 12, 0, 0, 0, 0};
  uc_reg_read(uc_, UC_ARM_REG_CP_REG, &vbar);
  next_pc_after_entry_ = static_cast<uint32_t>(vbar.val) + 0x18;
}

// --- debugger control ---------------------------------------------------------------------

void CortexA9::add_breakpoint(uint32_t address) {
  breakpoints_.insert(address & ~1u);
  update_debug_hook();
}

void CortexA9::remove_breakpoint(uint32_t address) {
  breakpoints_.erase(address & ~1u);
  update_debug_hook();
}

void CortexA9::request_step() {
  stepping_ = true;
  step_started_ = false;
  update_debug_hook();
}

void CortexA9::request_stop(DebugStop reason) {
  requested_stop_.store(static_cast<int>(reason));
  stop_wake_->event.notify(sc_core::SC_ZERO_TIME);
}

void CortexA9::request_stop_from_host() {
  requested_stop_.store(static_cast<int>(DebugStop::Interrupt));
  stop_wake_->async_request_update();  // the thread-safe way into the kernel
}

void CortexA9::set_watching(bool on) {
  watching_ = on;
  if (!on) watch_stop_pending_ = false;
  update_debug_hook();
}

namespace {
constexpr int kCoreRegisters[] = {
    UC_ARM_REG_R0,  UC_ARM_REG_R1, UC_ARM_REG_R2, UC_ARM_REG_R3, UC_ARM_REG_R4,  UC_ARM_REG_R5,
    UC_ARM_REG_R6,  UC_ARM_REG_R7, UC_ARM_REG_R8, UC_ARM_REG_R9, UC_ARM_REG_R10, UC_ARM_REG_R11,
    UC_ARM_REG_R12, UC_ARM_REG_SP, UC_ARM_REG_LR, UC_ARM_REG_PC, UC_ARM_REG_CPSR};
}  // namespace

uint32_t CortexA9::read_register(unsigned index) const {
  uint32_t value = 0;
  if (index < std::size(kCoreRegisters)) uc_reg_read(uc_, kCoreRegisters[index], &value);
  return value;
}

void CortexA9::write_register(unsigned index, uint32_t value) {
  if (index >= std::size(kCoreRegisters)) return;
  if (index == 15) value &= ~1u;  // the state is CPSR.T's, not the PC's bit 0
  uc_reg_write(uc_, kCoreRegisters[index], &value);
}

uint64_t CortexA9::read_vfp(unsigned d) const {
  uint64_t value = 0;
  if (d < 32) uc_reg_read(uc_, UC_ARM_REG_D0 + static_cast<int>(d), &value);
  return value;
}

void CortexA9::write_vfp(unsigned d, uint64_t value) {
  if (d < 32) uc_reg_write(uc_, UC_ARM_REG_D0 + static_cast<int>(d), &value);
}

uint32_t CortexA9::read_fpscr() const {
  uint32_t value = 0;
  uc_reg_read(uc_, UC_ARM_REG_FPSCR, &value);
  return value;
}

void CortexA9::write_fpscr(uint32_t value) {
  uc_reg_write(uc_, UC_ARM_REG_FPSCR, &value);
}

bool CortexA9::read_memory(uint32_t address, void* out, uint32_t size) const {
  return uc_mem_read(uc_, address, out, size) == UC_ERR_OK;
}

unsigned CortexA9::debug_access(bool write, uint64_t address, uint8_t* data, unsigned length) {
  tlm::tlm_generic_payload gp;
  gp.set_command(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND);
  gp.set_address(address);
  gp.set_data_ptr(data);
  gp.set_data_length(length);
  gp.set_streaming_width(length);
  const unsigned moved = socket->transport_dbg(gp);
  if (write && moved) retranslate(address, address + moved);
  return moved;
}

void CortexA9::retranslate(uint64_t begin, uint64_t end) {
  // Code written behind unicorn's back (the DMI storage) keeps its old
  // translation until the blocks over it are dropped.
  if (!started_) return;
  for (const ElfSegment& seg : image_.segments) {
    if (!seg.executable) continue;
    const uint64_t lo = std::max<uint64_t>(begin, seg.address);
    const uint64_t hi = std::min<uint64_t>(end, seg.address + seg.memory_size);
    if (lo < hi) uc_ctl_remove_cache(uc_, lo, hi);
  }
}

void CortexA9::update_debug_hook() {
  const bool code_needed = !breakpoints_.empty() || stepping_ || watching_;
  const bool watch_needed = watching_;
  if (code_needed == code_hook_on_ && watch_needed == watch_hook_on_) return;
  if (code_needed != code_hook_on_) {
    if (code_needed) {
      check(uc_hook_add(uc_, &code_hook_, UC_HOOK_CODE, reinterpret_cast<void*>(&CortexA9::on_code),
                        this, 1, 0),
            "add the debugger's instruction hook");
    } else {
      uc_hook_del(uc_, code_hook_);
    }
    code_hook_on_ = code_needed;
  }
  if (watch_needed != watch_hook_on_) {
    if (watch_needed) {
      check(uc_hook_add(uc_, &watch_hook_, UC_HOOK_MEM_READ | UC_HOOK_MEM_WRITE,
                        reinterpret_cast<void*>(&CortexA9::on_watch), this, ram_base_,
                        ram_base_ + ram_size_ - 1),
            "add the debugger's watch hook");
    } else {
      uc_hook_del(uc_, watch_hook_);
    }
    watch_hook_on_ = watch_needed;
  }
  // Translated blocks keep the hooks they were translated with: retranslate
  // the firmware's code (a whole-cache flush costs tens of milliseconds).
  for (const ElfSegment& seg : image_.segments)
    if (seg.executable) retranslate(seg.address, seg.address + seg.memory_size);
}

void CortexA9::on_watch(uc_engine*, uc_mem_type type, uint64_t address, int size, int64_t,
                        void* user) {
  auto* self = static_cast<CortexA9*>(user);
  if (self->replaying_ || !self->watch_filter) return;
  if (self->watch_filter(address, static_cast<unsigned>(size), type == UC_MEM_WRITE))
    self->watch_stop_pending_ = true;
}

void CortexA9::on_code(uc_engine*, uint64_t address, uint32_t, void* user) {
  auto* self = static_cast<CortexA9*>(user);
  if (self->replaying_) return;
  const auto pc = static_cast<uint32_t>(address);
  const bool resumed_here = pc == self->skip_breakpoint_at_;
  self->skip_breakpoint_at_ = kNoPc;
  // Measured on unicorn 2.0.1: inside a Thumb IT block the hook is not
  // called for an instruction whose condition fails, and a stop requested
  // for one whose condition holds takes effect an instruction later. So no
  // stop is taken inside: an IT instruction and the 1-4 instructions it
  // makes conditional run as one step.
  const bool in_it_block = pc > self->it_start_ && pc < self->it_end_;
  if (self->block_thumb_) {
    const uint8_t* code = self->ram_ + (pc - self->ram_base_);
    uint16_t halfword = 0;
    std::memcpy(&halfword, code, sizeof halfword);
    if ((halfword & 0xFF00u) == 0xBF00u && (halfword & 0xFu) != 0) {  // IT{x{y{z}}}
      const unsigned n = 4 - static_cast<unsigned>(__builtin_ctz(halfword & 0xFu));
      uint32_t end = 2;
      for (unsigned i = 0; i < n; ++i) {
        uint16_t h = 0;
        std::memcpy(&h, code + end, sizeof h);
        end += (h >> 11) >= 0x1D ? 4 : 2;  // 32-bit Thumb-2 or 16-bit
      }
      self->it_start_ = pc;
      self->it_end_ = pc + end;
    }
  }
  if (in_it_block) {
    if (self->stepping_) self->step_started_ = true;
    return;
  }
  if (self->watch_stop_pending_) {  // the previous instruction's access matched
    self->watch_stop_pending_ = false;
    self->debug_stop(DebugStop::Watch, pc);
    return;
  }
  if (self->stepping_) {
    if (self->step_started_) {
      self->debug_stop(DebugStop::Step, pc);
      return;
    }
    self->step_started_ = true;  // this is the instruction to step over: let it run
    return;
  }
  if (!resumed_here && self->breakpoints_.count(pc)) self->debug_stop(DebugStop::Breakpoint, pc);
}

void CortexA9::debug_stop(DebugStop reason, uint32_t pc) {
  // The block hook counted the whole block; the instructions from `pc` on
  // have not run (they are counted again when the block resumes there).
  const uint32_t end = block_address_ + block_size_;
  if (pc >= block_address_ && pc < end) {
    const uint64_t not_run = block_instructions(ram_ + (pc - ram_base_), end - pc, block_thumb_);
    instructions_ -= not_run;
  }
  debug_stopped_ = true;
  debug_reason_ = reason;
  hook_stopped_ = true;
  uc_emu_stop(uc_);
}

uint32_t CortexA9::current_pc() const {
  uint32_t pc = 0, cpsr = 0;
  uc_reg_read(uc_, UC_ARM_REG_PC, &pc);
  uc_reg_read(uc_, UC_ARM_REG_CPSR, &cpsr);
  if (cpsr & (1u << 5)) pc |= 1u;  // unicorn takes the Thumb state from bit 0
  return pc;
}

void CortexA9::serve_debug_stop(DebugStop reason, uint32_t& pc, bool in_checked_block) {
  stepping_ = false;          // any stop ends a step
  requested_stop_.store(-1);  // and answers a stop request made meanwhile
  if (on_debug_stop) on_debug_stop(reason, pc);
  const uint32_t stopped_at = pc;
  pc = current_pc();  // the debugger may have moved it
  // Resuming inside a block whose checks ran: the block from here is not a
  // new one. A moved PC is a new start.
  resume_pc_ = in_checked_block && pc == stopped_at ? pc & ~1u : kNoPc;
  refresh_block_checks();
  skip_breakpoint_at_ = pc & ~1u;
  update_debug_hook();
}

void CortexA9::run() {
  map_memory();
  started_ = true;
  uint32_t pc = image_.entry;
  if (stop_at_start_) {
    const uint32_t entry = pc & ~1u;
    uc_reg_write(uc_, UC_ARM_REG_PC, &entry);
    serve_debug_stop(DebugStop::Start, pc, false);
  }
  while (!halted_) {
    hook_stopped_ = false;
    read_irq_line();
    stopped_before_ = kNoPc;
    const uc_err err = uc_emu_start(uc_, pc, 0xFFFFFFFFull, 0, 0);
    pc = current_pc();
    if (stopped_before_ != kNoPc && (pc & ~1u) != stopped_before_) {
      // Measured on unicorn 2.0.1: stopped by the block hook right after a
      // one-instruction block translated with the instruction hook (a
      // debugger's step), the PC reads as that block's start, not the
      // stopping block's. The block hook knows where it stopped.
      pc = stopped_before_ | (pc & 1u);
      const uint32_t at = stopped_before_;
      uc_reg_write(uc_, UC_ARM_REG_PC, &at);
    }
    if (faulted_) {
      locate_fault(pc);
      fault(fault_, fault_address_);
    }
    if (err == UC_ERR_INSN_INVALID) fault("undefined instruction", pc & ~1u);
    if (err != UC_ERR_OK) fault(std::string("ISS error: ") + uc_strerror(err), pc & ~1u);
    if (debug_stopped_) {
      // No sync(): the quantum runs on as if nothing had stopped it.
      debug_stopped_ = false;
      serve_debug_stop(debug_reason_, pc, true);
      continue;
    }
    if (irq_entry_) {
      irq_entry_ = false;
      next_pc_after_entry_ = pc;
      if (irq.read()) enter_irq(pc);
      pc = next_pc_after_entry_;
      sync();
      continue;
    }
    if (!halted_ && !hook_stopped_ && stopped_at_wfi(pc)) {
      if (watch_stop_pending_) {  // the access before the WFI matched
        watch_stop_pending_ = false;
        serve_debug_stop(DebugStop::Watch, pc, false);
      }
      // WFI: no instructions until the IRQ line rises (or a debugger stops the CPU here).
      sync();
      const sc_core::sc_time start = sc_core::sc_time_stamp();
      sleeping_ = true;
      while (!irq.read()) {
        wait(irq.posedge_event() | stop_wake_->event);
        const int reason = requested_stop_.exchange(-1);
        if (reason >= 0) serve_debug_stop(static_cast<DebugStop>(reason), pc, false);
      }
      sleeping_ = false;
      idle_ += sc_core::sc_time_stamp() - start;
      continue;
    }
    if (quantum_instructions() >= config_.quantum_instructions) sync();
  }
  sync();
  sc_core::sc_stop();
}

}  // namespace vp
