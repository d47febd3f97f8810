#include "register_bank.h"

#include <cstring>

#include "error_reason.h"

namespace vp {

namespace {
bool readable(RegisterAccess a) {
  return a != RegisterAccess::WO;
}
bool writable(RegisterAccess a) {
  return a == RegisterAccess::RW || a == RegisterAccess::WO || a == RegisterAccess::W1C;
}
}  // namespace

RegisterBank::RegisterBank(std::string device, const RegisterInfo* table, size_t entries)
    : device_(std::move(device)), table_(table), entries_(entries), hooks_(entries) {
  uint32_t end = 0;
  for (size_t e = 0; e < entries; ++e) {
    const RegisterInfo& r = table[e];
    end = std::max(end, r.offset + (r.count - 1) * r.stride + 4);
  }
  by_word_.assign(end / 4, -1);
  for (size_t e = 0; e < entries; ++e) {
    const RegisterInfo& r = table[e];
    if (r.offset % 4 || (r.count > 1 && r.stride % 4) || r.count == 0)
      throw std::logic_error(device_ + ": register " + r.name + " is not 32-bit aligned");
    for (uint32_t i = 0; i < r.count; ++i) {
      const uint32_t word = (r.offset + i * r.stride) / 4;
      if (by_word_[word] >= 0)
        throw std::logic_error(device_ + ": registers " + r.name + " and " + name_at(word * 4) +
                               " overlap");
      by_word_[word] = static_cast<int32_t>(slots_.size());
      slots_.push_back(Slot{r.reset, r.reset, static_cast<uint16_t>(e), static_cast<uint16_t>(i)});
    }
  }
}

int RegisterBank::slot_of(uint32_t offset) const {
  if (offset % 4 || offset / 4 >= by_word_.size()) return -1;
  return by_word_[offset / 4];
}

const RegisterInfo* RegisterBank::decode(uint32_t offset, unsigned* index) const {
  const int s = slot_of(offset);
  if (s < 0) return nullptr;
  if (index) *index = slots_[static_cast<size_t>(s)].index;
  return &table_[slots_[static_cast<size_t>(s)].entry];
}

std::string RegisterBank::name_at(uint32_t offset) const {
  unsigned index = 0;
  const RegisterInfo* r = decode(offset, &index);
  if (!r) return {};
  return r->count > 1 ? std::string(r->name) + "[" + std::to_string(index) + "]" : r->name;
}

RegisterBank::Slot& RegisterBank::slot(uint32_t offset) {
  const int s = slot_of(offset);
  if (s < 0) throw std::logic_error(device_ + ": no register at offset " + std::to_string(offset));
  return slots_[static_cast<size_t>(s)];
}

const RegisterBank::Slot& RegisterBank::slot(uint32_t offset) const {
  return const_cast<RegisterBank*>(this)->slot(offset);
}

RegisterBank::Hooks& RegisterBank::hooks(uint32_t offset) {
  return hooks_[slot(offset).entry];
}

void RegisterBank::compute(uint32_t offset, std::function<uint32_t(const RegisterEvent&)> f) {
  hooks(offset).compute = std::move(f);
}
void RegisterBank::on_read(uint32_t offset, std::function<void(const RegisterEvent&)> f) {
  hooks(offset).on_read = std::move(f);
}
void RegisterBank::on_write(uint32_t offset, std::function<void(const RegisterEvent&)> f) {
  hooks(offset).on_write = std::move(f);
}

uint32_t RegisterBank::get(uint32_t offset) const {
  return slot(offset).value;
}
void RegisterBank::set(uint32_t offset, uint32_t value) {
  slot(offset).value = value;
}
uint32_t& RegisterBank::at(uint32_t offset) {
  return slot(offset).value;
}

void RegisterBank::set_reset_value(uint32_t offset, uint32_t value) {
  Slot& s = slot(offset);
  s.reset = s.value = value;
}

void RegisterBank::reset() {
  for (Slot& s : slots_) s.value = s.reset;
}

uint32_t RegisterBank::read_value(const Slot& s, const sc_core::sc_time& time) const {
  const Hooks& h = hooks_[s.entry];
  if (!h.compute) return s.value;
  RegisterEvent e;
  e.index = s.index;
  e.value = s.value;
  e.time = time;
  return h.compute(e);
}

bool RegisterBank::peek(uint32_t offset, uint32_t& value) const {
  const int s = slot_of(offset);
  if (s < 0 || !readable(table_[slots_[static_cast<size_t>(s)].entry].access)) return false;
  value = read_value(slots_[static_cast<size_t>(s)], sc_core::sc_time_stamp());
  return true;
}

bool RegisterBank::has_side_effects(uint32_t offset) const {
  const Hooks& h = hooks_[slot(offset).entry];
  return h.on_read || h.on_write;
}

bool RegisterBank::is_computed(uint32_t offset) const {
  return static_cast<bool>(hooks_[slot(offset).entry].compute);
}

void RegisterBank::transport(tlm::tlm_generic_payload& gp, const sc_core::sc_time& time) {
  if (gp.get_command() == tlm::TLM_IGNORE_COMMAND) {
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return;
  }
  if (gp.get_data_length() != 4 || (gp.get_streaming_width() && gp.get_streaming_width() < 4)) {
    gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  const uint64_t address = gp.get_address();
  const int found = address > UINT32_MAX ? -1 : slot_of(static_cast<uint32_t>(address));
  if (found < 0) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  Slot& s = slots_[static_cast<size_t>(found)];
  const RegisterInfo& r = table_[s.entry];
  const Hooks& h = hooks_[s.entry];
  uint8_t* data = gp.get_data_ptr();
  // Byte enables: a 32-bit mask of the bytes taking part.
  uint32_t enabled = 0xFFFFFFFFu;
  if (const uint8_t* be = gp.get_byte_enable_ptr()) {
    const unsigned be_length = gp.get_byte_enable_length();
    enabled = 0;
    for (unsigned i = 0; i < 4; ++i)
      if (be_length && be[i % be_length] == TLM_BYTE_ENABLED) enabled |= 0xFFu << (8 * i);
  }
  RegisterEvent e;
  e.index = s.index;
  e.time = time;
  try {
    if (gp.is_read()) {
      if (!readable(r.access)) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
      }
      e.value = read_value(s, time);
      for (unsigned i = 0; i < 4; ++i)
        if (enabled & (0xFFu << (8 * i))) data[i] = static_cast<uint8_t>(e.value >> (8 * i));
      if (r.access == RegisterAccess::RC) s.value &= ~r.mask;
      if (h.on_read) h.on_read(e);
    } else {
      if (!writable(r.access)) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
      }
      uint32_t written = 0;
      std::memcpy(&written, data, 4);
      e.old = s.value;
      e.data = (written & enabled) | (s.value & ~enabled);
      if (r.access == RegisterAccess::W1C)
        s.value &= ~(e.data & enabled & r.mask);
      else
        s.value = (s.value & ~(r.mask & enabled)) | (written & r.mask & enabled);
      e.value = s.value;
      if (h.on_write) h.on_write(e);
    }
  } catch (const RegisterError& error) {
    fail_with_reason(gp, tlm::TLM_GENERIC_ERROR_RESPONSE, error.what());
    return;
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned RegisterBank::transport_dbg(tlm::tlm_generic_payload& gp) {
  const uint64_t address = gp.get_address();
  const unsigned length = gp.get_data_length();
  if (address % 4 || length % 4 || address + length > uint64_t{by_word_.size()} * 4) return 0;
  for (unsigned done = 0; done < length; done += 4)
    if (slot_of(static_cast<uint32_t>(address + done)) < 0) return 0;
  uint8_t* data = gp.get_data_ptr();
  for (unsigned done = 0; done < length; done += 4) {
    const auto offset = static_cast<uint32_t>(address + done);
    if (gp.is_read()) {
      uint32_t v = 0;
      if (!peek(offset, v)) v = 0;  // a write-only register reads as 0 to a debugger
      std::memcpy(data + done, &v, 4);
    } else if (gp.is_write()) {
      uint32_t v = 0;
      std::memcpy(&v, data + done, 4);
      slot(offset).value = v;
    }
  }
  return length;
}

}  // namespace vp
