// A register table's rows (regs.h's X-macro expanded, register_bank.h has
// the columns and the access rules), without SystemC: the scenario layer's
// component descriptors name their tables, and READMEs show them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace vp {

enum class RegisterAccess { RW, WO, RO, W1C, RC };

struct RegisterInfo {
  const char* name;
  uint32_t offset;
  uint32_t count;   // array elements (1: a single register)
  uint32_t stride;  // bytes from one element to the next
  RegisterAccess access;
  uint32_t reset;
  uint32_t mask;  // RW/WO: writable bits; W1C: bits a 1 clears; RC: bits a read clears
  const char* meaning;
};

// Expands a regs.h table: `constexpr RegisterInfo kTable[] = {UART_REGISTERS(SLAMVP_REGISTER)};`
#define SLAMVP_REGISTER(name, offset, count, stride, access, reset, mask, meaning) \
  ::vp::RegisterInfo{#name, offset, count,  stride, ::vp::RegisterAccess::access,  \
                     reset, mask,   meaning},

const char* to_string(RegisterAccess a);

// The table as a Markdown table (register, offset, access, reset, mask,
// meaning), for the device READMEs; a test keeps those equal to it.
std::string markdown_table(const RegisterInfo* table, size_t entries);

}  // namespace vp
