// A generic-payload extension in which every component that makes a
// transaction wait (an arbiter, a full queue, a busy data bus) adds the time
// it waited. Initiators attach it and read it back to report wait_ns; a
// transaction without it is simply not accounted.
#pragma once

#include <systemc>
#include <tlm>

namespace vp {

struct TransactionTiming : tlm::tlm_extension<TransactionTiming> {
  sc_core::sc_time wait = sc_core::SC_ZERO_TIME;

  tlm::tlm_extension_base* clone() const override { return new TransactionTiming(*this); }
  void copy_from(const tlm::tlm_extension_base& other) override {
    wait = static_cast<const TransactionTiming&>(other).wait;
  }

  // Adds `t` to the payload's extension, if it carries one.
  static void add_wait(tlm::tlm_generic_payload& gp, const sc_core::sc_time& t) {
    if (auto* ext = gp.get_extension<TransactionTiming>()) ext->wait += t;
  }
};

}  // namespace vp
