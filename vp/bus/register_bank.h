// A device's registers, from the table in its regs.h. The table is data
// (name, offset, array count and stride, access rule, reset value, mask,
// meaning); the bank stores every register, applies the access rule and the
// one bad-access rule below, and calls the device back only for side effects.
//
// A regs.h declares its table as an X-macro beside its #defines, still plain
// C (the firmware includes the same header and pays nothing for it):
//
//   #define UART_REGISTERS(R) (backslash)
//     R(CR, UART_CR, 1, 0, RW, 0, 0xFFFFFFFFu, "control") (backslash) ...
//
// columns: name, offset, count, stride, access, reset, mask, meaning, where
// access is RW (mask: the bits a write changes), WO (the same, reads are
// refused), RO (writes are refused), W1C (a write of 1 clears a bit of mask,
// the other bits are read only) or RC (read only; a bus read clears the bits
// of mask after returning them). count > 1 makes an array of `count`
// registers `stride` bytes apart (the correlator's slots, GIC priorities).
//
// Bus accesses (transport):
//   - 4-byte accesses only: another data length or streaming width is
//     TLM_BURST_ERROR_RESPONSE;
//   - an address not 4-byte aligned, or one no register decodes, is
//     TLM_ADDRESS_ERROR_RESPONSE;
//   - a read of a WO register or a write of an RO/RC register is
//     TLM_COMMAND_ERROR_RESPONSE;
//   - byte enables are honoured: a write changes only the enabled bytes, a
//     read fills only them;
//   - a side effect that cannot be carried out (a report the platform
//     refuses) throws RegisterError: TLM_GENERIC_ERROR_RESPONSE with its reason.
// Debug accesses (transport_dbg) never run side effects: a read returns what
// a bus read would (computed values included) without acknowledging or
// clearing anything; a write stores the value as it is; any length that is
// a whole number of aligned registers is accepted.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "register_info.h"

namespace vp {

// Thrown by a side effect that cannot be carried out; the access fails with the reason.
struct RegisterError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What a callback learns of the access that triggered it.
struct RegisterEvent {
  unsigned index = 0;     // the element of a register array
  uint32_t value = 0;     // write: the register after the access rule; read: the value returned
  uint32_t old = 0;       // write: the register before
  uint32_t data = 0;      // write: the data written (over the old value where bytes were disabled)
  sc_core::sc_time time;  // the initiator's local time of the access
};

class RegisterBank {
 public:
  // `table` must outlive the bank (a constexpr array in the device's .cpp).
  RegisterBank(std::string device, const RegisterInfo* table, size_t entries);

  // Side effects, per register (an array's callback serves all its elements):
  // `compute`: the value a read returns, instead of the stored one; must be
  //            free of side effects (debug reads call it too).
  // `on_read`: after a bus read has returned its value (acknowledge, pop).
  // `on_write`: after a bus write has been stored by the access rule; may set
  //            the register again (clamping) or act on the data.
  void compute(uint32_t offset, std::function<uint32_t(const RegisterEvent&)> f);
  void on_read(uint32_t offset, std::function<void(const RegisterEvent&)> f);
  void on_write(uint32_t offset, std::function<void(const RegisterEvent&)> f);

  // The stored value of the register at `offset` (element 0 of an array:
  // `offset` may name any element). Hardware-side access: no rules.
  uint32_t get(uint32_t offset) const;
  void set(uint32_t offset, uint32_t value);
  uint32_t& at(uint32_t offset);
  // The reset value of one register (a scenario's defaults), applied now and at each reset().
  void set_reset_value(uint32_t offset, uint32_t value);
  void reset();  // every register to its reset value

  // A bus access at `time` (the initiator's local time).
  void transport(tlm::tlm_generic_payload& gp, const sc_core::sc_time& time);
  // A debug access: no side effects; returns the bytes transferred (0: refused).
  unsigned transport_dbg(tlm::tlm_generic_payload& gp);
  // What a debug read of one register returns (false: no register there).
  bool peek(uint32_t offset, uint32_t& value) const;
  // Whether the device acts on a bus read or write of the register at
  // `offset` (its compute, on_read or on_write callbacks), beyond the table's rule.
  bool has_side_effects(uint32_t offset) const;
  bool is_computed(uint32_t offset) const;

  // The table, for tests and documentation.
  const RegisterInfo* table() const { return table_; }
  size_t entries() const { return entries_; }
  // The register at `offset`: its table entry and element, or nullptr.
  const RegisterInfo* decode(uint32_t offset, unsigned* index = nullptr) const;
  // "NAME" or "NAME[i]" of the register at `offset` ("" if none).
  std::string name_at(uint32_t offset) const;
  const std::string& device() const { return device_; }

 private:
  struct Slot {
    uint32_t value = 0;
    uint32_t reset = 0;
    uint16_t entry = 0;  // index into the table
    uint16_t index = 0;  // array element
  };
  struct Hooks {
    std::function<uint32_t(const RegisterEvent&)> compute;
    std::function<void(const RegisterEvent&)> on_read, on_write;
  };
  int slot_of(uint32_t offset) const;
  Slot& slot(uint32_t offset);
  const Slot& slot(uint32_t offset) const;
  Hooks& hooks(uint32_t offset);
  uint32_t read_value(const Slot& s, const sc_core::sc_time& time) const;

  std::string device_;
  const RegisterInfo* table_;
  size_t entries_;
  std::vector<Slot> slots_;
  std::vector<int32_t> by_word_;  // offset / 4 -> slot (-1: nothing there)
  std::vector<Hooks> hooks_;      // per table entry
};

}  // namespace vp
