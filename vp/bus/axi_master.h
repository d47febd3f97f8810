// The master side of an AXI port for models that move data (VDMA, AXI DMA):
// TLM-2.0 AT base protocol with up to `outstanding` transactions in flight,
// request exclusion (a BEGIN_REQ only after the previous END_REQ), responses
// accepted at once. Each transaction is recorded under bus.masters.NAME and
// as a slice on the owner's bus track.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "vp/bus/device.h"
#include "vp/bus/master_stats.h"
#include "vp/kernel/pool.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"

namespace vp {

class AxiMasterPort : public sc_core::sc_module, public tlm::tlm_mm_interface {
 public:
  tlm_utils::simple_initiator_socket<AxiMasterPort> socket;

  // Called when the response arrives (`at`: its time, now or a little later),
  // from the interconnect's process: record and notify, never wait.
  using Done = std::function<void(const tlm::tlm_generic_payload&, const sc_core::sc_time& at)>;

  // `bus_bytes`: the port's data width (AxSIZE); `master`: the name in
  // bus.masters and of its trace tracks (one per transaction slot, so slices
  // on a track never overlap) under the trace process `process`.
  AxiMasterPort(sc_core::sc_module_name name, const std::string& master, unsigned bus_bytes,
                unsigned outstanding, StatsRegistry& stats, Tracer& tracer,
                const std::string& process);
  // A DMA engine's port: named "master", the engine's instance name in
  // bus.masters and as its trace process, bursts of up to `max_burst_beats`.
  AxiMasterPort(const Services& services, const std::string& engine, unsigned bus_bytes,
                uint64_t outstanding, uint64_t max_burst_beats);
  ~AxiMasterPort() override;

  // The longest burst the engine issues, in bytes (max_burst_beats x bus width).
  unsigned burst_bytes() const { return burst_bytes_; }

  // Issue one INCR transaction; from an SC_THREAD. Waits while `outstanding`
  // are in flight or the previous request is not yet accepted, then until
  // this request is accepted (END_REQ). Write data is copied; read data is
  // copied to `read_into` (valid until `done`) when the response comes.
  void write(uint64_t address, const uint8_t* data, unsigned length, Done done = {});
  void read(uint64_t address, uint8_t* read_into, unsigned length, Done done = {});

  unsigned in_flight() const { return static_cast<unsigned>(in_flight_.size()); }

  // Whether a request could go out now (a slot free, the request channel
  // free); else wait_for_room() waits for the next change that may allow it.
  // For masters with a schedule of their own (traffic generators).
  bool can_issue() const;
  void wait_for_room();

  void set_qos(uint8_t qos) { qos_ = qos; }  // AxQOS of the requests from now on
  // false: bus slices without the response status (the traffic generators' form).
  bool trace_status = true;
  // false: write() and read() return once the request is sent, not accepted
  // (for a master that schedules itself with can_issue and wait_for_room).
  bool wait_for_acceptance = true;

  void free(tlm::tlm_generic_payload* gp) override;  // tlm_mm_interface

 private:
  struct InFlight {
    sc_core::sc_time issued;
    uint8_t* read_into = nullptr;
    Done done;
    unsigned slot = 0;
  };
  struct Buffer {
    std::unique_ptr<uint8_t[]> bytes;
    unsigned size = 0;
  };
  std::map<tlm::tlm_generic_payload*, Buffer> buffers_;
  void issue(bool write, uint64_t address, uint8_t* data, unsigned length, Done done);
  tlm::tlm_sync_enum nb_transport_bw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay);
  void end_of_request(tlm::tlm_generic_payload& gp, const sc_core::sc_time& delay);
  void complete(tlm::tlm_generic_payload& gp, const sc_core::sc_time& at);

  unsigned bus_bytes_, outstanding_;
  unsigned burst_bytes_ = 0;
  std::vector<std::unique_ptr<tlm::tlm_generic_payload>> pool_;
  std::vector<tlm::tlm_generic_payload*> free_list_;
  // At most `outstanding` entries, found by payload (never iterated): no
  // tree node per transaction.
  InFlightRecords<tlm::tlm_generic_payload, InFlight> in_flight_;
  tlm::tlm_generic_payload* pending_request_ = nullptr;
  sc_core::sc_time request_free_at_;
  sc_core::sc_event end_req_, response_;
  uint32_t next_id_ = 0;
  uint8_t qos_ = 0;
  MasterStats stats_;
  Tracer& tracer_;
  std::vector<TraceTrack> slot_tracks_;
  std::vector<bool> slot_busy_;
};

}  // namespace vp
