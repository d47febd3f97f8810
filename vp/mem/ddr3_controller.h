// The DDR3 memory controller (`platform.ddr.model: ddr3`). Several ports,
// each with its own queue; a port arbiter that moves one request per DDR
// clock from the port queues into the request queue (round robin or fixed
// priority); a scheduler that picks from the request queue (FR-FCFS: the
// oldest row hit, else the oldest; FCFS: the oldest) and places the
// request's DRAM commands with Ddr3Device. A request leaves the request
// queue at its last column command; its response (read data or write
// acknowledge) goes back at the end of its DRAM data transfer.
//
// Each port has a read queue and a write queue (AXI's channels are
// independent): socket binding 2i is port i's reads, 2i + 1 its writes.
//
// Transport: the AT base protocol (BEGIN_REQ / END_REQ / BEGIN_RESP /
// END_RESP; a full port queue holds back END_REQ) and b_transport for LT
// initiators.
// transport_dbg and DMI give direct access to the storage.
#pragma once

#include <tlm_utils/multi_passthrough_target_socket.h>

#include <deque>
#include <map>
#include <memory>
#include <systemc>
#include <tlm>
#include <vector>

#include "ddr3_timing.h"
#include "host_memory.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/payload_queue.h"
#include "vp/kernel/pool.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/kernel/windowed.h"
#include "vp/mem/ddr_config.h"

namespace vp {

class Ddr3Controller : public sc_core::sc_module {
 public:
  tlm_utils::multi_passthrough_target_socket<Ddr3Controller> socket;

  Ddr3Controller(sc_core::sc_module_name name, const DdrConfig& config, StatsRegistry& stats,
                 Tracer& tracer, Duration counter_window);
  ~Ddr3Controller() override;

  HostMemory& storage() { return storage_; }

  // End of run: refreshes due by `end` and the counter tracks.
  void finish(const sc_core::sc_time& end);

 private:
  struct Request {
    tlm::tlm_generic_payload* gp;
    int port;
    uint64_t sequence;  // arrival order, for "oldest"
    sc_core::sc_time arrival;
    sc_core::sc_event* done = nullptr;  // set for b_transport requests
  };
  struct Port {
    int index = 0;  // its socket binding
    DdrPortConfig config;
    std::deque<Request> queue;
    std::deque<Request> waiting;  // arrived while the queue was full (END_REQ held back)
    std::unique_ptr<PayloadEventQueue<tlm::tlm_generic_payload>> responses;
    sc_core::sc_event end_resp;
    Counter* bytes = nullptr;
    Counter* transactions = nullptr;
    Histogram* queue_wait = nullptr;
  };

  tlm::tlm_sync_enum nb_transport_fw(int port, tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay);
  void b_transport(int port, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned transport_dbg(int port, tlm::tlm_generic_payload& gp);
  bool get_direct_mem_ptr(int port, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);

  void arrival_thread();
  void arbiter_thread();
  void scheduler_thread();
  void release_thread();
  void response_thread(int port);

  void admit(Request r);           // into its port queue, or waiting
  void enqueue(const Request& r);  // into its port queue, with END_REQ
  int pick_port();                 // port arbitration
  bool any_port_queued() const;    // a request in some port queue
  size_t pick_request();           // in-order policies: index into queue_
  // fr_fcfs: the request to take a command at `cycle` (index into queue_),
  // or -1 and in `*next` the earliest cycle one could.
  long pick_ready(uint64_t cycle, uint64_t* next) const;
  bool eligible(size_t index, unsigned qos_level) const;
  unsigned qos_level() const;
  static unsigned qos_of(const Request& r);
  bool conflicts_with_older(size_t index) const;
  void execute(const Request& r, uint64_t now_cycle, uint64_t* first_command, uint64_t* last_cas,
               uint64_t* data_end);
  void set_queue_level();
  void wait_until_cycle(uint64_t cycle);

  DdrConfig config_;
  ClockDomain clock_;
  HostMemory storage_;
  Ddr3Device device_;
  std::vector<std::unique_ptr<Port>> ports_;
  std::deque<Request> queue_;  // the request queue (not yet scheduled)
  size_t in_banks_ = 0;        // scheduled, holding a queue entry until their last column command
  uint64_t next_sequence_ = 0;
  int last_port_ = -1;
  // Requests between their BEGIN_REQ (or b_transport) and their arrival: the
  // port they came on, and the blocking caller's event.
  InFlightMap<tlm::tlm_generic_payload, Port> arriving_;
  InFlightMap<tlm::tlm_generic_payload, sc_core::sc_event> blocking_done_;

  PayloadEventQueue<tlm::tlm_generic_payload> arrivals_;
  PayloadEventQueue<tlm::tlm_generic_payload> releases_;
  sc_core::sc_event arbiter_wake_;
  sc_core::sc_event scheduler_wake_;
  sc_core::sc_event space_freed_;
  // What the port arbiter sleeps on (either event): built once, not an
  // event list allocated by operator| at every sleep.
  sc_core::sc_event_or_list arbiter_sleep_;

  Counter& bytes_;
  Counter& reads_;
  Counter& writes_;
  Counter& row_hits_;
  Counter& row_misses_;
  Counter& row_closed_;

  Tracer& tracer_;
  TraceTrack track_;
  WindowedActivity activity_;
  WindowedLevel queue_level_;
};

}  // namespace vp
