// Address decoder: routes each transaction from any initiator to the target
// whose address range contains it, with the address made relative to that
// target's base. An address no target claims gets TLM_ADDRESS_ERROR_RESPONSE
// (the initiator reports it). Forwards b_transport, transport_dbg and DMI
// (translating DMI ranges back to global addresses, and invalidations too).
// It adds no time: bus timing belongs to the interconnect that wraps it.
#pragma once

#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>

#include <string>
#include <systemc>
#include <tlm>
#include <vector>

namespace vp {

class Router : public sc_core::sc_module {
 public:
  tlm_utils::multi_passthrough_target_socket<Router> target_socket;        // initiators bind here
  tlm_utils::multi_passthrough_initiator_socket<Router> initiator_socket;  // targets bind here

  explicit Router(sc_core::sc_module_name name);

  // Declares that initiator_socket[port] serves [base, base + size). Ranges
  // must not overlap (throws std::invalid_argument naming both).
  void map(unsigned port, uint64_t base, uint64_t size, const std::string& target_name);

  // Binds `target` to the next initiator port and maps it at [base, base + size).
  template <typename TargetSocket>
  void attach(TargetSocket& target, uint64_t base, uint64_t size, const std::string& name) {
    initiator_socket.bind(target);
    map(bound_++, base, size, name);
  }

  // Maps the target its owner has bound to the next initiator port.
  void map_bound(uint64_t base, uint64_t size, const std::string& name) {
    map(bound_++, base, size, name);
  }

  // A window with no target in this platform (a device the scenario leaves
  // out): an access gets TLM_ADDRESS_ERROR_RESPONSE, with a reason naming the
  // window and `why`, as a real interconnect answers DECERR for a slave that
  // is not there.
  void reserve(uint64_t base, uint64_t size, const std::string& name, const std::string& why);

  struct Region {
    int port;  // -1: reserved, nothing bound
    std::string why;
    uint64_t base;
    uint64_t size;
    std::string name;
  };
  const Region* decode(uint64_t address) const;

 private:
  void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned transport_dbg(int id, tlm::tlm_generic_payload& gp);
  bool get_direct_mem_ptr(int id, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
  void invalidate_direct_mem_ptr(int port, sc_dt::uint64 start, sc_dt::uint64 end);

  std::vector<Region> regions_;
  unsigned bound_ = 0;  // initiator ports bound by attach()
};

}  // namespace vp
