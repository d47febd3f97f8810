// A device's register window driven as the CPU drives it (b_transport at a
// local time) and as a debugger reads it (transport_dbg), and the checks
// every device passes, derived from the register table in its regs.h:
// reset values, the access rules, the one bad-access rule, and debug reads
// that change nothing.
#pragma once

#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <cstring>
#include <map>
#include <string>
#include <systemc>
#include <tlm>
#include <utility>
#include <vector>

#include "tests/support/services.h"
#include "vp/bus/device.h"
#include "vp/bus/error_reason.h"

namespace test {

inline sc_core::sc_time ns(double v) {
  return sc_core::sc_time(v, sc_core::SC_NS);
}
inline sc_core::sc_time us(double v) {
  return sc_core::sc_time(v, sc_core::SC_US);
}

struct RegisterPort : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<RegisterPort> socket{"socket"};
  std::string reason;  // the target's reason for the last error, if it gave one
  explicit RegisterPort(sc_core::sc_module_name n) : sc_module(n) {}
  explicit RegisterPort(vp::Device& device, sc_core::sc_module_name n = "cpu") : sc_module(n) {
    socket.bind(device.socket);
  }

  // One bus access of `length` bytes at `offset`, `delay` ahead of SystemC time.
  tlm::tlm_response_status access(tlm::tlm_command command, uint64_t offset, uint32_t& value,
                                  unsigned length = 4, const uint8_t* byte_enables = nullptr,
                                  sc_core::sc_time delay = sc_core::SC_ZERO_TIME) {
    uint8_t data[8] = {};
    std::memcpy(data, &value, 4);
    tlm::tlm_generic_payload gp;
    gp.set_command(command);
    gp.set_address(offset);
    gp.set_data_ptr(data);
    gp.set_data_length(length);
    gp.set_streaming_width(length);
    if (byte_enables) {
      gp.set_byte_enable_ptr(const_cast<uint8_t*>(byte_enables));
      gp.set_byte_enable_length(4);
    }
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    vp::ErrorReason why;
    gp.set_extension(&why);
    socket->b_transport(gp, delay);
    gp.clear_extension(&why);
    reason = why.text;
    std::memcpy(&value, data, 4);
    return gp.get_response_status();
  }
  uint32_t read(uint64_t offset, sc_core::sc_time delay = sc_core::SC_ZERO_TIME) {
    uint32_t v = 0;
    EXPECT_EQ(access(tlm::TLM_READ_COMMAND, offset, v, 4, nullptr, delay), tlm::TLM_OK_RESPONSE)
        << "read at " << offset;
    return v;
  }
  void write(uint64_t offset, uint32_t value, sc_core::sc_time delay = sc_core::SC_ZERO_TIME) {
    EXPECT_EQ(access(tlm::TLM_WRITE_COMMAND, offset, value, 4, nullptr, delay),
              tlm::TLM_OK_RESPONSE)
        << "write at " << offset << ": " << reason;
  }
  // A debug read of `words` registers from `offset`; the bytes it returned.
  unsigned debug_read(uint64_t offset, uint32_t* values, unsigned words = 1) {
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_READ_COMMAND);
    gp.set_address(offset);
    gp.set_data_ptr(reinterpret_cast<uint8_t*>(values));
    gp.set_data_length(4 * words);
    gp.set_streaming_width(4 * words);
    return socket->transport_dbg(gp);
  }
};

// A device built on its own shared services, its registers on a port;
// elaborated. `extra`: the constructor's arguments after the services.
template <class D>
struct DeviceBench {
  ServiceSet shared;
  D device;
  RegisterPort cpu;
  template <class... Extra>
  explicit DeviceBench(const char* name, Extra&&... extra)
      : device(name, shared.services, std::forward<Extra>(extra)...), cpu(device) {
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
  }
};

// Every register's offset (each element of an array), in table order.
inline std::vector<uint32_t> register_offsets(const vp::RegisterBank& bank) {
  std::vector<uint32_t> offsets;
  for (size_t e = 0; e < bank.entries(); ++e) {
    const vp::RegisterInfo& r = bank.table()[e];
    for (uint32_t i = 0; i < r.count; ++i) offsets.push_back(r.offset + i * r.stride);
  }
  return offsets;
}

// After construction, every register reads its table reset value, by debug
// read and (where a read has no side effect) by bus read; `reads_at_reset`
// gives what the registers the device computes, or whose reset the scenario
// sets, read instead.
inline void expect_reset_values(vp::Device& device, RegisterPort& port,
                                const std::map<uint32_t, uint32_t>& reads_at_reset = {}) {
  const vp::RegisterBank& bank = device.registers();
  for (uint32_t offset : register_offsets(bank)) {
    unsigned index = 0;
    const vp::RegisterInfo& r = *bank.decode(offset, &index);
    const std::string name = bank.name_at(offset);
    const auto given = reads_at_reset.find(offset);
    if (r.access == vp::RegisterAccess::WO) {
      uint32_t v = 0xDEADBEEF;
      ASSERT_EQ(port.debug_read(offset, &v), 4u) << name;
      EXPECT_EQ(v, 0u) << name << ": a write-only register reads 0 to a debugger";
      continue;
    }
    const uint32_t expected = given != reads_at_reset.end() ? given->second : r.reset;
    uint32_t v = 0;
    ASSERT_EQ(port.debug_read(offset, &v), 4u) << name;
    EXPECT_EQ(v, expected) << name;
    if (!bank.has_side_effects(offset) && r.access != vp::RegisterAccess::RC) {
      EXPECT_EQ(port.read(offset), expected) << name;
    }
  }
}

// The access rules of the table, on the registers whose accesses have no
// side effect: RW and WO change the bits of mask only, RO refuses writes.
inline void expect_access_rules(vp::Device& device, RegisterPort& port) {
  vp::RegisterBank& bank = device.registers();
  for (uint32_t offset : register_offsets(bank)) {
    const vp::RegisterInfo& r = *bank.decode(offset);
    const std::string name = bank.name_at(offset);
    if (bank.has_side_effects(offset) || bank.is_computed(offset)) continue;
    const uint32_t before = bank.get(offset);
    if (r.access == vp::RegisterAccess::RW || r.access == vp::RegisterAccess::WO) {
      port.write(offset, 0xFFFFFFFFu);
      EXPECT_EQ(bank.get(offset), before | r.mask) << name;
      port.write(offset, 0);
      EXPECT_EQ(bank.get(offset), before & ~r.mask) << name;
      // Byte enables: only byte 1 is written.
      const uint8_t byte1[4] = {0, 0xFF, 0, 0};
      uint32_t ones = 0xFFFFFFFFu;
      EXPECT_EQ(port.access(tlm::TLM_WRITE_COMMAND, offset, ones, 4, byte1), tlm::TLM_OK_RESPONSE);
      EXPECT_EQ(bank.get(offset), (before & ~r.mask) | (r.mask & 0xFF00u)) << name;
      bank.set(offset, before);
    } else if (r.access == vp::RegisterAccess::W1C) {
      bank.set(offset, 0xFFFFFFFFu);
      port.write(offset, 0xFFFFFFFFu);
      EXPECT_EQ(bank.get(offset), ~r.mask) << name << ": ones clear the bits of mask only";
      bank.set(offset, before);
    }
  }
}

// The one bad-access rule (vp/bus/register_bank.h), for every register, and
// for an offset no register decodes.
inline void expect_bad_access_rule(vp::Device& device, RegisterPort& port) {
  const vp::RegisterBank& bank = device.registers();
  uint32_t end = 0;
  for (uint32_t offset : register_offsets(bank)) {
    const vp::RegisterInfo& r = *bank.decode(offset);
    const std::string name = bank.name_at(offset);
    end = std::max(end, offset + 4);
    uint32_t v = 0;
    EXPECT_EQ(port.access(tlm::TLM_READ_COMMAND, offset, v, 2), tlm::TLM_BURST_ERROR_RESPONSE)
        << name << ": 16-bit read";
    EXPECT_EQ(port.access(tlm::TLM_WRITE_COMMAND, offset, v, 1), tlm::TLM_BURST_ERROR_RESPONSE)
        << name << ": 8-bit write";
    EXPECT_EQ(port.access(tlm::TLM_READ_COMMAND, offset + 2, v), tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << name << ": misaligned";
    if (r.access == vp::RegisterAccess::WO) {
      EXPECT_EQ(port.access(tlm::TLM_READ_COMMAND, offset, v), tlm::TLM_COMMAND_ERROR_RESPONSE)
          << name << ": read of a write-only register";
    }
    if (r.access == vp::RegisterAccess::RO || r.access == vp::RegisterAccess::RC) {
      EXPECT_EQ(port.access(tlm::TLM_WRITE_COMMAND, offset, v), tlm::TLM_COMMAND_ERROR_RESPONSE)
          << name << ": write of a read-only register";
    }
  }
  uint32_t v = 0;
  EXPECT_EQ(port.access(tlm::TLM_READ_COMMAND, end, v), tlm::TLM_ADDRESS_ERROR_RESPONSE)
      << "past the last register";
  EXPECT_EQ(port.access(tlm::TLM_WRITE_COMMAND, end, v), tlm::TLM_ADDRESS_ERROR_RESPONSE)
      << "past the last register";
  for (uint32_t offset = 0; offset < end; offset += 4) {
    if (bank.decode(offset)) continue;  // the first gap in the map, if there is one
    EXPECT_EQ(port.access(tlm::TLM_READ_COMMAND, offset, v), tlm::TLM_ADDRESS_ERROR_RESPONSE)
        << "unmapped offset " << offset;
    break;
  }
}

// Debug reads of every register, one by one and as one block over the whole
// window, change nothing the device holds and agree with each other.
inline void expect_debug_reads_without_side_effects(vp::Device& device, RegisterPort& port) {
  const vp::RegisterBank& bank = device.registers();
  const std::vector<uint32_t> offsets = register_offsets(bank);
  std::vector<uint32_t> stored, first;
  for (uint32_t offset : offsets) stored.push_back(bank.get(offset));
  for (uint32_t offset : offsets) {
    uint32_t v = 0;
    ASSERT_EQ(port.debug_read(offset, &v), 4u) << bank.name_at(offset);
    first.push_back(v);
  }
  for (size_t i = 0; i < offsets.size(); ++i) {
    uint32_t v = 0;
    ASSERT_EQ(port.debug_read(offsets[i], &v), 4u);
    EXPECT_EQ(v, first[i]) << bank.name_at(offsets[i]) << ": a second debug read";
    EXPECT_EQ(bank.get(offsets[i]), stored[i]) << bank.name_at(offsets[i]) << " changed";
  }
  // A block read across a gap is refused, as a debugger reading unmapped bytes would be.
  uint32_t block[2] = {};
  for (uint32_t offset : offsets) {
    if (!bank.decode(offset + 4)) {
      EXPECT_EQ(port.debug_read(offset, block, 2), 0u) << bank.name_at(offset) << " + a gap";
    }
  }
}

// All four, on a device just built.
inline void expect_register_table_behaviour(
    vp::Device& device, RegisterPort& port,
    const std::map<uint32_t, uint32_t>& reads_at_reset = {}) {
  expect_debug_reads_without_side_effects(device, port);
  expect_reset_values(device, port, reads_at_reset);
  expect_bad_access_rule(device, port);
  expect_access_rules(device, port);
}

}  // namespace test
