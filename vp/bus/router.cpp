#include "router.h"

#include <stdexcept>

#include "error_reason.h"
#include "vp/config/address_range.h"
#include "vp/config/units.h"

namespace vp {

Router::Router(sc_core::sc_module_name name)
    : sc_module(name), target_socket("target_socket"), initiator_socket("initiator_socket") {
  target_socket.register_b_transport(this, &Router::b_transport);
  target_socket.register_transport_dbg(this, &Router::transport_dbg);
  target_socket.register_get_direct_mem_ptr(this, &Router::get_direct_mem_ptr);
  initiator_socket.register_invalidate_direct_mem_ptr(this, &Router::invalidate_direct_mem_ptr);
}

void Router::map(unsigned port, uint64_t base, uint64_t size, const std::string& target_name) {
  const AddressRange range{base, size};
  if (!range.end())
    throw std::invalid_argument("address range of '" + target_name + "' " + range.text());
  for (const Region& r : regions_) {
    const AddressRange other{r.base, r.size};
    if (base < *other.end() && r.base < *range.end()) {
      throw std::invalid_argument("address range of '" + target_name + "' " + range.text() +
                                  " overlaps '" + r.name + "' " + other.text());
    }
  }
  regions_.push_back(Region{static_cast<int>(port), {}, base, size, target_name});
}

void Router::reserve(uint64_t base, uint64_t size, const std::string& name,
                     const std::string& why) {
  map(0, base, size, name);
  regions_.back().port = -1;
  regions_.back().why = why;
}

const Router::Region* Router::decode(uint64_t address) const {
  for (const Region& r : regions_) {
    if (address >= r.base && address - r.base < r.size) return &r;
  }
  return nullptr;
}

void Router::b_transport(int, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  const uint64_t address = gp.get_address();
  const Region* r = decode(address);
  // The whole access must fall in one target.
  if (!r || address - r->base + gp.get_data_length() > r->size) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  if (r->port < 0) {
    fail_with_reason(
        gp, tlm::TLM_ADDRESS_ERROR_RESPONSE,
        "no " + r->name + " at " + format_hex(r->base) + " in this platform (" + r->why + ")");
    return;
  }
  gp.set_address(address - r->base);
  initiator_socket[static_cast<unsigned>(r->port)]->b_transport(gp, delay);
  gp.set_address(address);
}

unsigned Router::transport_dbg(int, tlm::tlm_generic_payload& gp) {
  const uint64_t address = gp.get_address();
  const Region* r = decode(address);
  if (!r || r->port < 0) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return 0;
  }
  gp.set_address(address - r->base);
  const unsigned n = initiator_socket[static_cast<unsigned>(r->port)]->transport_dbg(gp);
  gp.set_address(address);
  return n;
}

bool Router::get_direct_mem_ptr(int, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
  const uint64_t address = gp.get_address();
  const Region* r = decode(address);
  if (!r || r->port < 0) {
    dmi.set_start_address(0);
    dmi.set_end_address(~sc_dt::uint64(0));
    return false;
  }
  gp.set_address(address - r->base);
  const bool granted =
      initiator_socket[static_cast<unsigned>(r->port)]->get_direct_mem_ptr(gp, dmi);
  gp.set_address(address);
  // Back to global addresses, clipped to the region.
  const uint64_t end = std::min<uint64_t>(dmi.get_end_address(), r->size - 1);
  dmi.set_start_address(dmi.get_start_address() + r->base);
  dmi.set_end_address(end + r->base);
  return granted;
}

void Router::invalidate_direct_mem_ptr(int port, sc_dt::uint64 start, sc_dt::uint64 end) {
  for (const Region& r : regions_) {
    if (r.port != port) continue;
    const uint64_t last = std::min<uint64_t>(end, r.size - 1);
    for (unsigned i = 0; i < target_socket.size(); ++i) {
      target_socket[i]->invalidate_direct_mem_ptr(start + r.base, last + r.base);
    }
  }
}

}  // namespace vp
