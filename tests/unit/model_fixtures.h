// Small helpers for model tests: an initiator whose socket tests call
// directly, and a recording target.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <systemc>
#include <tlm>
#include <vector>

#include "vp/bus/transaction_timing.h"

namespace test {

struct TestInitiator : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<TestInitiator> socket;
  explicit TestInitiator(sc_core::sc_module_name n) : sc_module(n), socket("socket") {}

  // One blocking access; returns the annotated delay.
  sc_core::sc_time access(tlm::tlm_command cmd, uint64_t address, uint8_t* data, unsigned length,
                          tlm::tlm_response_status* status = nullptr,
                          sc_core::sc_time delay = sc_core::SC_ZERO_TIME,
                          vp::TransactionTiming* ext = nullptr) {
    tlm::tlm_generic_payload gp;
    gp.set_command(cmd);
    gp.set_address(address);
    gp.set_data_ptr(data);
    gp.set_data_length(length);
    gp.set_streaming_width(length);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    if (ext) gp.set_extension(ext);
    socket->b_transport(gp, delay);
    if (ext) gp.clear_extension(ext);
    if (status) *status = gp.get_response_status();
    return delay;
  }
};

struct RecordingTarget : sc_core::sc_module {
  tlm_utils::simple_target_socket<RecordingTarget> socket;
  std::vector<uint64_t> addresses;
  explicit RecordingTarget(sc_core::sc_module_name n) : sc_module(n), socket("socket") {
    socket.register_b_transport(this, &RecordingTarget::b_transport);
    socket.register_transport_dbg(this, &RecordingTarget::transport_dbg);
  }
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
    addresses.push_back(gp.get_address());
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
  }
  unsigned transport_dbg(tlm::tlm_generic_payload& gp) {
    addresses.push_back(gp.get_address());
    return gp.get_data_length();
  }
};

}  // namespace test
