#include "gic.h"

#include <cstring>

#include "regs.h"

namespace vp {

GicLite::GicLite(sc_core::sc_module_name name) : sc_module(name), socket("socket"), irq("irq") {
  socket.register_b_transport(this, &GicLite::b_transport);
}

void GicLite::raise(unsigned input) {
  if (input >= GIC_INPUTS) return;
  pending_ |= 1u << input;
  update();
}

int GicLite::most_urgent_deliverable() const {
  // The running priority: the most urgent active input (256 = none active).
  unsigned running = 256;
  for (unsigned i = 0; i < GIC_INPUTS; ++i) {
    if (active_ & (1u << i)) running = std::min<unsigned>(running, priority_[i]);
  }
  int best = -1;
  for (unsigned i = 0; i < GIC_INPUTS; ++i) {
    const uint32_t bit = 1u << i;
    if (!(pending_ & enable_ & bit) || (active_ & bit)) continue;
    if (priority_[i] >= running) continue;  // must preempt what runs
    if (best < 0 || priority_[i] < priority_[static_cast<unsigned>(best)])
      best = static_cast<int>(i);
  }
  return best;
}

void GicLite::update() {
  irq.write(enabled_ && most_urgent_deliverable() >= 0);
}

void GicLite::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
  const uint64_t offset = gp.get_address();
  if (gp.get_data_length() != 4 || offset % 4 != 0) {
    gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
    return;
  }
  uint32_t v = 0;
  std::memcpy(&v, gp.get_data_ptr(), 4);
  const bool priority_reg = offset >= GIC_PRIORITY(0) && offset < GIC_PRIORITY(GIC_INPUTS);
  if (gp.is_write()) {
    if (offset == GIC_CTRL)
      enabled_ = v & 1u;
    else if (offset == GIC_ENABLE_SET)
      enable_ |= v;
    else if (offset == GIC_ENABLE_CLR)
      enable_ &= ~v;
    else if (offset == GIC_EOI && v < GIC_INPUTS)
      active_ &= ~(1u << v);
    else if (offset == GIC_SET_PENDING)
      pending_ |= v;
    else if (priority_reg)
      priority_[(offset - GIC_PRIORITY(0)) / 4] = static_cast<uint8_t>(v);
    else {
      gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return;
    }
  } else {
    if (offset == GIC_CTRL)
      v = enabled_;
    else if (offset == GIC_ENABLE_SET)
      v = enable_;
    else if (offset == GIC_PENDING)
      v = pending_;
    else if (offset == GIC_ACTIVE)
      v = active_;
    else if (offset == GIC_ACK) {
      const int id = most_urgent_deliverable();
      if (id < 0) {
        v = GIC_SPURIOUS;
      } else {
        v = static_cast<uint32_t>(id);
        pending_ &= ~(1u << id);
        active_ |= 1u << id;
      }
    } else if (priority_reg) {
      v = priority_[(offset - GIC_PRIORITY(0)) / 4];
    } else {
      gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
      return;
    }
    std::memcpy(gp.get_data_ptr(), &v, 4);
  }
  update();
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace vp
