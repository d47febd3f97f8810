// The AXI interconnect between the masters and the DDR controller.
//
// Each port (platform.bus.ports) is where one master attaches, with its own
// clock, data width and outstanding limits. Reads and writes are separate
// channels, as in AXI:
//   read:  the address is accepted on the first port-clock edge the AR
//          channel is free (one per clock); after request_latency_cycles it
//          reaches the switch; the DDR returns the data; after
//          response_latency_cycles the read-data channel carries it to the
//          master in ceil(bytes / width) beats (store and forward per burst).
//   write: the write-data channel carries the data in ceil(bytes / width)
//          beats from the first edge it is free (the address is accepted
//          when its data starts); request_latency_cycles after the last beat
//          the burst reaches the switch; the write response returns
//          response_latency_cycles after the DDR's.
// Bursts that cross 4 KiB or exceed max_burst_beats are split; the master
// sees one response when every piece is done. At the switch, one arbiter per
// DDR port and channel forwards one burst per switch clock, when the DDR
// port accepts it, choosing by round robin, fixed port priority, or AxQOS
// (higher first, round robin within a level). Addresses outside the DDR get
// TLM_ADDRESS_ERROR_RESPONSE (DECERR) after the port's latencies.
//
// Masters use the AT base protocol (a port beyond its outstanding limit
// holds back END_REQ) or b_transport; the DDR side is AT.
#pragma once

#include <tlm_utils/multi_passthrough_target_socket.h>
#include <tlm_utils/simple_initiator_socket.h>

#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <systemc>
#include <tlm>
#include <vector>

#include "axi.h"
#include "vp/bus/bus_config.h"
#include "vp/kernel/clock.h"
#include "vp/kernel/payload_queue.h"
#include "vp/kernel/pool.h"
#include "vp/kernel/stats.h"
#include "vp/kernel/trace.h"
#include "vp/kernel/waves.h"
#include "vp/kernel/windowed.h"
#include "vp/mem/ddr_config.h"

namespace vp {

class Interconnect : public sc_core::sc_module, public tlm::tlm_mm_interface {
 public:
  using TargetSocket =
      tlm_utils::multi_passthrough_target_socket<Interconnect, 32, tlm::tlm_base_protocol_types, 0,
                                                 sc_core::SC_ZERO_OR_MORE_BOUND>;
  using DdrSocket = tlm_utils::simple_initiator_socket_tagged<Interconnect>;

  TargetSocket target_socket;  // masters, through attach()
  // Towards the DDR controller: two per DDR port (reads, writes) in the
  // order of platform.ddr.ports; bind them in this order.
  std::vector<std::unique_ptr<DdrSocket>> ddr_sockets;

  Interconnect(sc_core::sc_module_name name, const BusConfig& bus, const DdrConfig& ddr,
               StatsRegistry& stats, Tracer& tracer, Duration counter_window);
  ~Interconnect() override;

  // Binds a master's initiator socket to the port named `port`.
  template <class InitiatorSocket>
  void attach(InitiatorSocket& socket, const std::string& port) {
    const int index = port_index(port);
    set_binding(index, static_cast<int>(port_of_binding_.size()));
    port_of_binding_.push_back(index);
    socket.bind(target_socket);
  }
  int port_index(const std::string& name) const;
  unsigned port_bytes(int port) const;

  void finish(const sc_core::sc_time& end);
  void free(tlm::tlm_generic_payload* gp) override;
  // waves.vcd: bus.PORT.reads_outstanding and bus.PORT.writes_outstanding.
  void attach_waves(Waves& waves);
  // Called as each master's transaction completes (its response is on its
  // way back, the data moved), with the master's port: a debugger's watchpoints.
  std::function<void(int port, const tlm::tlm_generic_payload& gp)>
      on_response;  // tlm_mm_interface for burst pieces

 private:
  struct Transaction;
  struct Piece {
    Transaction* parent;
    tlm::tlm_generic_payload* gp;
    sc_core::sc_time ready;  // at the switch
    uint64_t sequence;
    uint8_t qos;
  };
  struct Transaction {
    tlm::tlm_generic_payload* gp = nullptr;
    int port = 0;
    bool write = false;
    sc_core::sc_time arrival;
    sc_core::sc_event* done = nullptr;  // b_transport
    unsigned pieces_left = 0;
    sc_core::sc_time finished;  // the response time so far
    sc_core::sc_time waited;
    bool error = false;
  };
  struct Port;
  struct Channel;

  tlm::tlm_sync_enum nb_transport_fw(int binding, tlm::tlm_generic_payload& gp,
                                     tlm::tlm_phase& phase, sc_core::sc_time& delay);
  void b_transport(int binding, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  unsigned transport_dbg(int binding, tlm::tlm_generic_payload& gp);
  bool get_direct_mem_ptr(int binding, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
  tlm::tlm_sync_enum nb_transport_bw(int socket, tlm::tlm_generic_payload& gp,
                                     tlm::tlm_phase& phase, sc_core::sc_time& delay);
  void invalidate_direct_mem_ptr(int socket, sc_dt::uint64 start, sc_dt::uint64 end);

  void set_binding(int port, int binding);
  Transaction* new_transaction();
  void delete_transaction(Transaction* t);
  Piece* new_piece(const Piece& p);
  void delete_piece(Piece* p);
  void arrival_thread();
  void piece_thread();
  void channel_thread(size_t channel);
  void response_thread(int port);

  void request(Transaction* t);  // outstanding limit, then accept
  void accept(Transaction* t);
  void piece_done(Piece* piece, const sc_core::sc_time& at);
  void transaction_done(Transaction* t);
  size_t pick(Channel& c);
  tlm::tlm_generic_payload* allocate_piece();
  bool in_ddr(const tlm::tlm_generic_payload& gp) const;

  BusConfig bus_;
  uint64_t ddr_base_, ddr_size_;
  ClockDomain switch_clock_;
  std::vector<std::unique_ptr<Port>> ports_;
  std::vector<std::unique_ptr<Channel>> channels_;  // 2 * DDR port + (0 read, 1 write)
  std::vector<int> port_of_binding_;
  uint64_t next_sequence_ = 0;
  std::vector<BurstPiece> split_scratch_;  // accept()'s pieces, reused

  // In flight: records reused from pools, found by payload without a tree.
  InFlightMap<tlm::tlm_generic_payload, Transaction> arriving_;
  InFlightMap<tlm::tlm_generic_payload, Piece> pieces_;
  ObjectPool<Transaction> transaction_pool_;  // owns every record; freed with the interconnect
  ObjectPool<Piece> piece_record_pool_;
  PayloadEventQueue<tlm::tlm_generic_payload> arrivals_;
  PayloadEventQueue<tlm::tlm_generic_payload> ready_pieces_;
  std::vector<std::unique_ptr<tlm::tlm_generic_payload>> piece_pool_;
  std::vector<tlm::tlm_generic_payload*> piece_free_;

  Tracer& tracer_;
};

}  // namespace vp
