#include "payload_access.h"

#include <algorithm>
#include <cstring>

namespace vp {

bool apply_payload(HostMemory& storage, tlm::tlm_generic_payload& gp) {
  const uint64_t offset = gp.get_address();
  const unsigned length = gp.get_data_length();
  const unsigned width = gp.get_streaming_width() ? gp.get_streaming_width() : length;
  if (!storage.contains(offset, std::min(width, length))) return false;
  uint8_t* mem = storage.data() + offset;
  uint8_t* data = gp.get_data_ptr();
  const uint8_t* be = gp.get_byte_enable_ptr();
  const unsigned be_len = gp.get_byte_enable_length();
  if (!(be && be_len) && width >= length) {  // the common case: one contiguous copy
    if (gp.is_read())
      std::memcpy(data, mem, length);
    else if (gp.is_write())
      std::memcpy(mem, data, length);
    return true;
  }
  for (unsigned i = 0; i < length; ++i) {
    if (be && be_len && be[i % be_len] == TLM_BYTE_DISABLED) continue;
    uint8_t* cell = mem + (i % width);  // a streaming width shorter than the data repeats the range
    if (gp.is_read())
      data[i] = *cell;
    else if (gp.is_write())
      *cell = data[i];
  }
  return true;
}

unsigned debug_transport(HostMemory& storage, tlm::tlm_generic_payload& gp) {
  const uint64_t offset = gp.get_address();
  if (offset >= storage.size()) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  const unsigned n =
      static_cast<unsigned>(std::min<uint64_t>(gp.get_data_length(), storage.size() - offset));
  if (gp.is_read())
    std::memcpy(gp.get_data_ptr(), storage.data() + offset, n);
  else if (gp.is_write())
    std::memcpy(storage.data() + offset, gp.get_data_ptr(), n);
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
  return n;
}

bool grant_dmi(HostMemory& storage, tlm::tlm_dmi& dmi, const sc_core::sc_time& read_latency,
               const sc_core::sc_time& write_latency) {
  dmi.allow_read_write();
  dmi.set_dmi_ptr(storage.data());
  dmi.set_start_address(0);
  dmi.set_end_address(storage.size() - 1);
  dmi.set_read_latency(read_latency);
  dmi.set_write_latency(write_latency);
  return true;
}

}  // namespace vp
