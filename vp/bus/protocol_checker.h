// A protocol checker, insertable between any initiator socket and the target
// socket it would bind to. It forwards every call unchanged and checks, per
// hop, the IEEE 1666-2011 TLM-2.0 rules and the AXI burst rules (ARM IHI
// 0022, AMBA AXI3/AXI4), reporting the rule broken with its clause:
//
//   gp.data_ptr            14.11 e)   no data pointer for a read or write
//   gp.data_length         14.12 d)   data length 0 for a read or write
//   gp.byte_enable_length  14.14 f)   byte enable pointer with length 0
//   gp.streaming_width     14.15 f)   streaming width 0
//   gp.dmi_allowed         14.16      initiator set dmi_allowed
//   gp.response_initial    14.17 e)   request sent with a response status set
//   gp.response_final      14.17      response delivered still INCOMPLETE
//   gp.modified            14.7       command, length or data pointer changed in flight
//   gp.extension_left      14.5 aa)   an extension set on a payload without memory manager
//                                     by the target side, still there after b_transport
//   bp.memory_manager      14.5 i)    nb_transport with no memory manager
//   bp.phase_path          15.2.3 c)  a phase sent on the wrong path
//   bp.phase_sequence      15.2.4     a phase out of sequence
//   bp.request_exclusion   15.2.6 e)  BEGIN_REQ before the previous END_REQ
//   bp.response_exclusion  15.2.6 f)  BEGIN_RESP before the previous END_RESP
//   bp.timing              15.2.7 c)  time annotation going backwards
//   bp.blocking_in_nb      15.2.10 c) b_transport within an nb_transport sequence
//   dmi.descriptor         11.2.5     DMI descriptor not in its initial state
//   dmi.range              11.2.5     granted DMI region does not contain the address
//   dbg.data_ptr           11.3.4 l)  debug transaction without data pointer
//   dbg.count              11.3.4     debug returned more bytes than asked
//   axi.4k                 A3.4.1     burst crosses a 4 KiB boundary
//   axi.burst_length       A3.4.1     INCR > max beats, WRAP not 2/4/8/16, FIXED > 16
//   axi.size               A3.4.1     beat size wider than the bus
//   axi.wrap_alignment     A3.4.1     WRAP start not aligned to the beat size
//   axi.data_length        A3.4.1     data does not fit the burst's beats
//   axi.exclusive          A7.2.4     exclusive access not a power of 2 <= 128 bytes, aligned
//
// In `report` mode a violation is an SC_ERROR (the run ends with the line);
// in `record` mode it is kept for inspection (tests of broken initiators).
#pragma once

#include <string>
#include <systemc>
#include <tlm>
#include <utility>
#include <vector>

#include "vp/kernel/pool.h"

namespace vp {

class ProtocolChecker : public sc_core::sc_module,
                        public tlm::tlm_fw_transport_if<>,
                        public tlm::tlm_bw_transport_if<> {
 public:
  tlm::tlm_target_socket<32> target_socket;        // the initiator binds here
  tlm::tlm_initiator_socket<32> initiator_socket;  // ...and this binds to the target

  enum class Mode { Report, Record };
  struct Violation {
    std::string rule;
    std::string clause;
    std::string what;
  };

  // `bus_bytes`: data width of this hop (AxSIZE limit); `max_burst_beats`:
  // the INCR limit (16 for AXI3). `burst_rules` false skips the 4 KiB, burst
  // length and data length rules, for a master's side of an interconnect
  // that splits long transactions into legal bursts.
  ProtocolChecker(sc_core::sc_module_name name, unsigned bus_bytes, unsigned max_burst_beats,
                  Mode mode = Mode::Report, bool burst_rules = true);

  const std::vector<Violation>& violations() const { return violations_; }
  bool violated(const std::string& rule) const;
  uint64_t checked_transactions() const { return checked_; }

  // tlm_fw_transport_if
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay) override;
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) override;
  bool get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) override;
  unsigned int transport_dbg(tlm::tlm_generic_payload& gp) override;
  // tlm_bw_transport_if
  tlm::tlm_sync_enum nb_transport_bw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay) override;
  void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end) override;

 private:
  struct State {
    tlm::tlm_phase phase = tlm::UNINITIALIZED_PHASE;
    sc_core::sc_time time;
    tlm::tlm_command command = tlm::TLM_IGNORE_COMMAND;
    unsigned length = 0;
    unsigned char* data = nullptr;
    bool blocking = false;
  };

  void fail(const tlm::tlm_generic_payload& gp, const char* rule, const char* clause,
            const std::string& what);
  void check_request(const tlm::tlm_generic_payload& gp, const char* where);
  void check_axi(const tlm::tlm_generic_payload& gp);
  void check_unmodified(const tlm::tlm_generic_payload& gp, const State& s, const char* where);
  void check_time(const tlm::tlm_generic_payload& gp, State& s, const sc_core::sc_time& delay,
                  const char* where);
  void backward_phase(tlm::tlm_generic_payload& gp, const tlm::tlm_phase& phase,
                      const sc_core::sc_time& delay, const char* where);
  void finished(const tlm::tlm_generic_payload& gp, const char* where, bool check_response = true);

  unsigned bus_bytes_;
  unsigned max_burst_beats_;
  Mode mode_;
  bool burst_rules_;
  // The transactions in flight through this hop (a handful: the outstanding
  // limits), found by payload; never iterated, so their order is no output.
  InFlightRecords<tlm::tlm_generic_payload, State> states_;
  const tlm::tlm_generic_payload* request_in_progress_ = nullptr;
  const tlm::tlm_generic_payload* response_in_progress_ = nullptr;
  std::vector<Violation> violations_;
  uint64_t checked_ = 0;
};

}  // namespace vp
